vigil_add_test(engine segment_fcm SOURCES tst_fuzzy_cmeans.cpp DEPS vigil_engine opencv_imgproc)
vigil_add_test(engine segment_threshold SOURCES tst_auto_threshold.cpp
               DEPS vigil_engine vigil_hw opencv_imgproc opencv_imgcodecs)

# Cross-check against scikit-image: needs a Python with skimage (Debian python3-skimage,
# usually the system python3, which may not be the first python3 on PATH). The test skips
# when none is found.
find_package(Python3 QUIET COMPONENTS Interpreter)
set(VIGIL_SKIMAGE_PYTHON "" CACHE FILEPATH "Python interpreter with scikit-image for the threshold cross-check")
if(NOT VIGIL_SKIMAGE_PYTHON)
  find_program(_vigil_system_python3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  foreach(candidate ${Python3_EXECUTABLE} ${_vigil_system_python3})
    execute_process(COMMAND ${candidate} -c "import skimage, imageio"
                    RESULT_VARIABLE _vigil_skimage_rc OUTPUT_QUIET ERROR_QUIET)
    if(_vigil_skimage_rc EQUAL 0)
      set(VIGIL_SKIMAGE_PYTHON ${candidate} CACHE FILEPATH "Python interpreter with scikit-image for the threshold cross-check" FORCE)
      break()
    endif()
  endforeach()
endif()
vigil_add_test(engine segment_threshold_skimage SOURCES tst_threshold_skimage.cpp
               DEPS vigil_engine opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
target_compile_definitions(tst_engine_segment_threshold_skimage PRIVATE
  VIGIL_SKIMAGE_PYTHON="${VIGIL_SKIMAGE_PYTHON}"
  VIGIL_SKIMAGE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/skimage_thresholds.py")
vigil_add_test(engine segment_peaks SOURCES tst_histogram_peaks.cpp DEPS vigil_engine opencv_imgproc)
# The private pixel-key code of the FCM passes, every vector path against the plain one.
vigil_add_test(engine segment_pixel_codes SOURCES tst_pixel_codes.cpp DEPS vigil_engine)
target_include_directories(tst_engine_segment_pixel_codes PRIVATE ${PROJECT_SOURCE_DIR}/engine/segment)
