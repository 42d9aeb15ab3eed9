vigil_add_test(hw renderer_physics SOURCES sim/tst_renderer_physics.cpp DEPS vigil_hw opencv_imgproc)
vigil_add_test(hw station_truth SOURCES sim/tst_station_truth.cpp DEPS vigil_hw opencv_imgproc opencv_imgcodecs)
vigil_add_test(hw furniture_scene SOURCES sim/tst_furniture_scene.cpp DEPS vigil_hw opencv_imgproc)
vigil_add_test(hw sim_station SOURCES sim/tst_sim_station.cpp DEPS vigil_hw)
vigil_add_test(hw relay_board SOURCES usb/tst_relay_board.cpp DEPS vigil_hw)
vigil_add_test(hw capture_sequence SOURCES capture/tst_capture_sequence.cpp DEPS vigil_hw)

# The real libusb path against emulated boards (umockdev's LD_PRELOAD wrapper).
find_program(UMOCKDEV_WRAPPER umockdev-wrapper REQUIRED)
pkg_check_modules(UMOCKDEV REQUIRED IMPORTED_TARGET umockdev-1.0)
add_executable(tst_hw_libusb_umockdev usb/tst_libusb_umockdev.cpp)
target_link_libraries(tst_hw_libusb_umockdev PRIVATE vigil_hw PkgConfig::UMOCKDEV vigil_test_support GTest::gtest)
add_test(NAME hw/libusb_umockdev COMMAND ${UMOCKDEV_WRAPPER} $<TARGET_FILE:tst_hw_libusb_umockdev>)
set_tests_properties(hw/libusb_umockdev PROPERTIES TIMEOUT 120)
vigil_add_test(hw camera_sources SOURCES camera/tst_camera_sources.cpp DEPS vigil_hw opencv_imgcodecs opencv_videoio)
vigil_add_test(hw camera_probe SOURCES camera/tst_camera_probe.cpp DEPS vigil_hw opencv_imgcodecs opencv_videoio)
vigil_add_test(hw station_config SOURCES station/tst_station_config.cpp DEPS vigil_hw opencv_imgcodecs)
vigil_add_test(hw frame_check SOURCES capture/tst_frame_check.cpp DEPS vigil_hw)
vigil_add_test(hw timing_calibration SOURCES capture/tst_timing_calibration.cpp DEPS vigil_hw)
# Frames at 60 fps on the real clock, counted late by whole frames: alone, so that another
# test's load cannot hold a frame back by one period (seen once at -j2 under load: delay 2 read 3).
set_tests_properties(hw/timing_calibration PROPERTIES RUN_SERIAL TRUE)
vigil_add_test(hw camera_health SOURCES camera/tst_camera_health.cpp DEPS vigil_hw)
# The OpenCV source against GStreamer's RTSP server (tests/support/rtsp_server.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
vigil_add_test(hw rtsp_camera SOURCES camera/tst_rtsp_camera.cpp DEPS vigil_hw opencv_imgcodecs TIMEOUT 120)
target_compile_definitions(tst_hw_rtsp_camera PRIVATE
  VIGIL_PYTHON="${Python3_EXECUTABLE}"
  VIGIL_RTSP_SERVER="${PROJECT_SOURCE_DIR}/tests/support/rtsp_server.py")
vigil_add_test(hw station_changes SOURCES station/tst_station_changes.cpp DEPS vigil_hw)
vigil_add_test(hw station_zones SOURCES station/tst_station_zones.cpp DEPS vigil_hw)
if(TARGET vigil_engine_planes)
  vigil_add_test(hw kinect_depth SOURCES sim/tst_kinect_depth.cpp DEPS vigil_hw opencv_imgproc)
  vigil_add_test(hw depth_sources SOURCES camera/tst_depth_sources.cpp DEPS vigil_hw opencv_imgcodecs)
endif()
