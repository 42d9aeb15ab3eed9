vigil_add_test(hw renderer_physics SOURCES sim/tst_renderer_physics.cpp DEPS vigil_hw opencv_imgproc)
vigil_add_test(hw station_truth SOURCES sim/tst_station_truth.cpp DEPS vigil_hw opencv_imgproc opencv_imgcodecs)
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
