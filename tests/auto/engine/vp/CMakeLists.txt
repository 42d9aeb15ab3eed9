vigil_add_test(engine vp_detector SOURCES tst_vp_detector.cpp DEPS vigil_engine vigil_hw opencv_imgproc)
vigil_add_test(engine vp_metrics SOURCES tst_vp_metrics.cpp DEPS vigil_engine)
# The Eurasian Cities ground truth is outside the project; its test skips when it is absent.
target_compile_definitions(tst_engine_vp_metrics PRIVATE
                           VIGIL_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
vigil_add_test(engine vp_manual SOURCES tst_manual_vp.cpp DEPS vigil_engine)
vigil_add_test(engine vp_bench_scenes SOURCES tst_vp_bench_scenes.cpp DEPS vigil_engine opencv_imgproc)
