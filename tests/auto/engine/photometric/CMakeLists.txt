vigil_add_test(engine photometric SOURCES tst_photometric.cpp
               DEPS vigil_engine vigil_hw opencv_imgproc opencv_imgcodecs)
vigil_add_test(engine photometric_sim SOURCES tst_photometric_sim.cpp
               DEPS vigil_engine vigil_hw opencv_imgproc)
# Real photographs (DiLiGenT) next to the project: skipped with a message when absent.
# VIGIL_PS_DATA in the environment overrides the folder.
vigil_add_test(engine photometric_diligent SOURCES tst_photometric_diligent.cpp
               DEPS vigil_engine opencv_imgproc)
target_compile_definitions(tst_engine_photometric_diligent PRIVATE
                           VIGIL_PS_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data/ps")
vigil_add_test(engine shadow_completion SOURCES tst_shadow_completion.cpp DEPS vigil_engine)
vigil_add_test(engine light_rise SOURCES tst_light_rise.cpp DEPS vigil_engine)
