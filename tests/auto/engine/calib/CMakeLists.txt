vigil_add_test(engine vp_calibration SOURCES tst_vp_calibration.cpp DEPS vigil_engine vigil_hw)
