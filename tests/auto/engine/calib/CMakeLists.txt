vigil_add_test(engine vp_calibration SOURCES tst_vp_calibration.cpp DEPS vigil_engine vigil_hw)
vigil_add_test(engine radial_from_lines SOURCES tst_radial_from_lines.cpp DEPS vigil_engine vigil_hw opencv_imgproc)
vigil_add_test(engine floor_model SOURCES tst_floor_model.cpp DEPS vigil_engine vigil_hw)
