vigil_add_test(hw renderer_physics SOURCES sim/tst_renderer_physics.cpp DEPS vigil_hw opencv_imgproc)
vigil_add_test(hw station_truth SOURCES sim/tst_station_truth.cpp DEPS vigil_hw opencv_imgproc opencv_imgcodecs)
vigil_add_test(hw sim_station SOURCES sim/tst_sim_station.cpp DEPS vigil_hw)
vigil_add_test(hw relay_board SOURCES usb/tst_relay_board.cpp DEPS vigil_hw)
