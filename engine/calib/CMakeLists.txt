vigil_add_library(vigil_engine_calib
  SOURCES vp_calibration.cpp
  PUBLIC_DEPS vigil_engine_core)
target_link_libraries(vigil_engine INTERFACE vigil_engine_calib)
