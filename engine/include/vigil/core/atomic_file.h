#pragma once
// Writing a small file all-or-nothing: the text goes to a temporary file beside it (owner-only
// from the start), is flushed to the disk, and is renamed over the old file. A reader sees the
// old file or the new one, never half of one; on any failure the old file is untouched.

#include <string>

namespace vigil {

// Throws OutputError naming `path` (folder missing or not writable, disk full, rename refused).
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace vigil
