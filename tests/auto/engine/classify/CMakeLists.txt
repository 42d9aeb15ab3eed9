vigil_add_test(engine classify SOURCES tst_classify.cpp DEPS vigil_engine vigil_hw opencv_imgproc
               TIMEOUT 600)
