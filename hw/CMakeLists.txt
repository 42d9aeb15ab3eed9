# hw/: devices behind small interfaces, and the simulated station. Uses engine types, never
# widgets; libusb lives only here. Qt-free, so vigil-cli needs no display.

vigil_add_library(vigil_hw_sim
  SOURCES sim/primitives.cpp sim/material.cpp sim/scene.cpp sim/renderer.cpp sim/sim_scene.cpp
          sim/render_set.cpp
  PUBLIC_DEPS vigil_engine nlohmann_json::nlohmann_json opencv_core
  PRIVATE_DEPS opencv_imgproc)

vigil_add_library(vigil_hw_devices
  SOURCES sim/sim_station.cpp
  PUBLIC_DEPS vigil_hw_sim Threads::Threads)

add_library(vigil_hw INTERFACE)
target_link_libraries(vigil_hw INTERFACE vigil_hw_sim vigil_hw_devices)
