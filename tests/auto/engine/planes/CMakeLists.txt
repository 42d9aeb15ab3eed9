if(TARGET vigil_engine_planes)
  vigil_add_test(engine planes SOURCES tst_planes.cpp DEPS vigil_engine opencv_imgcodecs)
endif()
