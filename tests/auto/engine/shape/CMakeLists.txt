vigil_add_test(engine shape SOURCES tst_shape.cpp DEPS vigil_engine opencv_imgproc)
