# app/: the composition root. vigil-cli (headless, no Qt) and vigil (the workstation).
# Wiring only: every algorithm lives in engine/ or hw/.

add_executable(vigil-cli
  cli/main.cpp cli/command.cpp cli/render_command.cpp)
target_link_libraries(vigil-cli PRIVATE vigil_engine vigil_hw CLI11::CLI11
                      nlohmann_json::nlohmann_json)
vigil_warnings(vigil-cli)

if(VIGIL_BUILD_GUI)
  add_subdirectory(gui)
endif()
