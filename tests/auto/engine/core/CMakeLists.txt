vigil_add_test(engine core SOURCES tst_core.cpp DEPS vigil_engine)
vigil_add_test(engine pinhole_camera SOURCES tst_pinhole_camera.cpp DEPS vigil_engine)
vigil_add_test(engine display_text SOURCES tst_display_text.cpp DEPS vigil_engine_core)
