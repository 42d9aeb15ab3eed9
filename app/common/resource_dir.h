#pragma once
// Where Vigil's read-only shared files (the object tree model, ...) are found at run time:
// <prefix>/share/vigil beside the running executable's <prefix>/bin, so an installed copy
// works wherever it was installed (relocatable) and never reads the build tree. Only an
// executable that still sits in its build folder falls back on the source's resources/.

#include <string>
#include <vector>

namespace vigil::app {

// The folders searched for a resource, in order: the installed data folder relative to the
// executable, then (only for an executable inside its build folder) the source's resources/.
std::vector<std::string> resourceFolders();

// The path of the shared file `name` (e.g. "object_tree.yml"). Throws InputError naming
// every folder searched when it is in none of them.
std::string findResource(const std::string& name);

}  // namespace vigil::app
