vigil_add_test(engine core SOURCES tst_core.cpp DEPS vigil_engine)
vigil_add_test(engine pinhole_camera SOURCES tst_pinhole_camera.cpp DEPS vigil_engine)
