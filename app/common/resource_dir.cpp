#include "resource_dir.h"

#include "vigil/core/error.h"

#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace vigil::app {
namespace {

// The running executable (Linux: /proc/self/exe), symlinks resolved.
fs::path executableDir() {
  std::error_code ec;
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

bool isInside(const fs::path& path, const fs::path& folder) {
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(folder, ec);
  if (ec || base.empty()) return false;
  auto p = path.begin();
  for (auto b = base.begin(); b != base.end(); ++b, ++p)
    if (p == path.end() || *p != *b) return false;
  return true;
}

}  // namespace

std::vector<std::string> resourceFolders() {
  std::vector<std::string> folders;
  const fs::path bin = executableDir();
  if (bin.empty()) return folders;
  // VIGIL_DATADIR_FROM_BINDIR: share/vigil relative to bin/ (GNUInstallDirs, set by CMake).
  folders.push_back((bin / VIGIL_DATADIR_FROM_BINDIR).lexically_normal().string());
#if defined(VIGIL_BUILD_DIR) && defined(VIGIL_SOURCE_RESOURCES)
  // A build-tree executable (tests, developers): the source's resources/. An installed
  // copy lives outside the build folder and never looks there.
  if (isInside(bin, VIGIL_BUILD_DIR)) folders.push_back(VIGIL_SOURCE_RESOURCES);
#endif
  return folders;
}

std::string findResource(const std::string& name) {
  const std::vector<std::string> folders = resourceFolders();
  std::string searched;
  for (const std::string& folder : folders) {
    const fs::path candidate = fs::path(folder) / name;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
    searched += (searched.empty() ? "" : ", ") + folder;
  }
  throw InputError("Vigil's shared file " + name + " is not installed (looked in " +
                   (searched.empty() ? std::string("no folder: the executable's path is unknown")
                                     : searched) +
                   "); reinstall the vigil package");
}

}  // namespace vigil::app
