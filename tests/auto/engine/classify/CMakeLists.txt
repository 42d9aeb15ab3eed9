vigil_add_test(engine classify SOURCES tst_classify.cpp DEPS vigil_engine vigil_hw opencv_imgproc
               TIMEOUT 600)
vigil_add_test(engine object_classifier SOURCES tst_object_classifier.cpp DEPS vigil_engine)
vigil_add_test(engine classify_lab SOURCES tst_classify_lab.cpp DEPS vigil_engine vigil_hw)
vigil_add_test(engine item_depth SOURCES tst_item_depth.cpp DEPS vigil_engine vigil_hw)
