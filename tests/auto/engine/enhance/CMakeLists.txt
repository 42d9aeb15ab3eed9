vigil_add_test(engine multi_frame SOURCES tst_multi_frame.cpp DEPS vigil_engine vigil_hw opencv_imgproc)
