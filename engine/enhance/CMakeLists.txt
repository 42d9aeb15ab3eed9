vigil_add_library(vigil_engine_enhance
  SOURCES multi_frame.cpp
  PUBLIC_DEPS vigil_engine_core
  PRIVATE_DEPS opencv_imgproc)
target_link_libraries(vigil_engine INTERFACE vigil_engine_enhance)
