# Shared by vigil-cli and vigil, Qt-free: demo incidents rendered by the simulated station,
# and where the installed shared files are (resource_dir.h).
vigil_add_library(vigil_app_common
  SOURCES demo_incidents.h demo_incidents.cpp resource_dir.h resource_dir.cpp
  PUBLIC_DEPS vigil_engine vigil_hw_sim
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_include_directories(vigil_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# share/vigil relative to bin/ (GNUInstallDirs), so an installed copy finds its files
# wherever the prefix is; the build-tree fallback applies only inside this build folder.
include(GNUInstallDirs)
file(RELATIVE_PATH vigil_datadir_from_bindir ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/vigil)
target_compile_definitions(vigil_app_common PRIVATE
  VIGIL_DATADIR_FROM_BINDIR="${vigil_datadir_from_bindir}"
  VIGIL_BUILD_DIR="${PROJECT_BINARY_DIR}"
  VIGIL_SOURCE_RESOURCES="${PROJECT_SOURCE_DIR}/resources")
