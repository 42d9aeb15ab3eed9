vigil_add_test(engine shape SOURCES tst_shape.cpp DEPS vigil_engine opencv_imgproc)
vigil_add_test(engine shape_bounds SOURCES tst_shape_bounds.cpp DEPS vigil_engine)
