# Shared by vigil-cli and vigil, Qt-free: demo incidents rendered by the simulated station.
vigil_add_library(vigil_app_common
  SOURCES demo_incidents.h demo_incidents.cpp
  PUBLIC_DEPS vigil_engine vigil_hw_sim
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_include_directories(vigil_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
