# app/: the composition root. vigil-cli (headless, no Qt) and vigil (the workstation).
# Wiring only: every algorithm lives in engine/ or hw/.

add_subdirectory(common)

# Every cli/*.cpp is part of vigil-cli; each *_command.cpp registers itself (command.h).
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(vigil-cli ${cli_sources})
target_include_directories(vigil-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(vigil-cli PRIVATE vigil_engine vigil_hw vigil_app_common CLI11::CLI11
                      nlohmann_json::nlohmann_json)
vigil_warnings(vigil-cli)
# `planes` exists when the engine could build its planes concern (PCL found).
if(TARGET vigil_engine_planes)
  target_compile_definitions(vigil-cli PRIVATE VIGIL_HAVE_PLANES)
endif()

if(VIGIL_BUILD_GUI)
  # The PDF report (Qt Gui only); vigil-cli links it for `incidents export --pdf` alone.
  add_subdirectory(report)
  target_link_libraries(vigil-cli PRIVATE vigil_report)
  target_compile_definitions(vigil-cli PRIVATE VIGIL_HAVE_REPORT)
  add_subdirectory(gui/station_files)
  add_subdirectory(gui)
  # The review screen and the login (their own folders under gui/, linked into vigil).
  add_subdirectory(gui/review)
  add_subdirectory(gui/login)
  target_link_libraries(vigil PRIVATE vigil_gui_login)
endif()
# The technician's commissioning screens (their own folder under gui/, linked into vigil).
if(VIGIL_BUILD_GUI)
  add_subdirectory(gui/commissioning)
  target_link_libraries(vigil PRIVATE vigil_gui_commissioning)
endif()
