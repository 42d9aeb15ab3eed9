#pragma once
// Text that came from outside (camera names, user names, notes, tags, audit details, file
// names) prepared to be shown to a person: on a screen, in a PDF, on a terminal. It is
// always shown as plain text (never markup); this makes sure its characters cannot deceive
// or break the layout either:
//  - control characters (C0, DEL) become their visible Unicode control pictures (ESC: ␛,
//    newline in one line: ␤), C1 controls and invalid UTF-8 become U+FFFD;
//  - explicit bidirectional formatting (LRE, RLE, PDF, LRO, RLO, LRI, RLI, FSI, PDI) becomes
//    U+FFFD, so a right-to-left override cannot reorder what follows (Trojan Source);
//    right-to-left scripts themselves are kept;
//  - at most maxChars characters, then "…" (a 10,000-character camera name stays one line).
#include <cstddef>
#include <string>

namespace vigil {

// One line: newlines and tabs are shown as pictures too.
std::string displayLine(const std::string& utf8, std::size_t maxChars = 200);
// Several lines (notes): newline and tab kept, every other rule as displayLine.
std::string displayText(const std::string& utf8, std::size_t maxChars = 20000);

}  // namespace vigil
