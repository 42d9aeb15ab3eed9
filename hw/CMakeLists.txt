# hw/: devices behind small interfaces, and the simulated station. Uses engine types, never
# widgets; libusb lives only here. Qt-free, so vigil-cli needs no display.

vigil_add_library(vigil_hw_sim
  SOURCES sim/primitives.cpp sim/material.cpp sim/scene.cpp sim/renderer.cpp sim/sim_scene.cpp sim/sim_people.cpp
          sim/sim_furniture.cpp
          sim/render_set.cpp sim/lab_cases.cpp sim/kinect_model.cpp
  PUBLIC_DEPS vigil_engine nlohmann_json::nlohmann_json opencv_core
  PRIVATE_DEPS opencv_imgproc)

# The relay boards' protocol on the injectable transport: the core and nothing else (the fuzz
# build links it without the simulator).
vigil_add_library(vigil_hw_usb
  SOURCES usb/relay_board.cpp usb/usb_relay_lights.cpp
  PUBLIC_DEPS vigil_engine_core Threads::Threads)

vigil_add_library(vigil_hw_devices
  SOURCES sim/sim_station.cpp sim/sim_clock.cpp
          capture/capture_sequence.cpp capture/frame_check.cpp capture/timing_calibration.cpp
          capture/light_watchdog.cpp capture/emergency_off.cpp
          camera/frame_source.cpp camera/opencv_source.cpp camera/folder_source.cpp
          camera/camera_probe.cpp camera/camera_health.cpp
          depth/depth_frame.cpp depth/depth_sources.cpp
  PUBLIC_DEPS vigil_hw_sim vigil_hw_usb Threads::Threads
  PRIVATE_DEPS opencv_videoio opencv_imgcodecs opencv_imgproc)

if(TARGET vigil_engine_planes)
  # The depth bench's cases are scored against the plane extraction's results.
  target_sources(vigil_hw_sim PRIVATE sim/depth_bench.cpp)
  # Depth folders play PCD/PLY clouds back through the engine's reader.
  target_compile_definitions(vigil_hw_devices PRIVATE VIGIL_HAVE_PLANES)
endif()

# The station configuration and the rigs it builds (every kind of camera and lights).
# The station file's strict reader alone: the core and nothing else (the fuzz build links it
# without the devices and the simulator).
vigil_add_library(vigil_hw_station_config
  SOURCES station/station_config.cpp
  PUBLIC_DEPS vigil_engine_core
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

vigil_add_library(vigil_hw_station
  SOURCES station/rig.cpp station/simulated_station.cpp
          station/station_changes.cpp station/station_zones.cpp
  PUBLIC_DEPS vigil_hw_station_config vigil_hw_devices
  PRIVATE_DEPS vigil_hw_libusb nlohmann_json::nlohmann_json)

# libusb stays in this one library.
vigil_add_library(vigil_hw_libusb
  SOURCES usb/libusb_transport.cpp
  PUBLIC_DEPS vigil_hw_devices
  PRIVATE_DEPS PkgConfig::LIBUSB)

add_library(vigil_hw INTERFACE)
target_link_libraries(vigil_hw INTERFACE vigil_hw_sim vigil_hw_devices vigil_hw_libusb vigil_hw_station)
