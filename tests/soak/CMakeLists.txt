# The hour-long soak of the workstation (issue 19): a measurement, not a CTest test.
#   tests/soak/run_soak.sh [--minutes N] [--out DIR]
if(TARGET vigil_gui AND TARGET vigil_gui_review)
  add_executable(vigil_soak soak.cpp)
  target_link_libraries(vigil_soak PRIVATE vigil_gui vigil_gui_review nlohmann_json::nlohmann_json)
  vigil_warnings(vigil_soak)
endif()
