vigil_add_library(vigil_engine_calib
  SOURCES vp_calibration.cpp radial_from_lines.cpp item_distance.cpp floor_model.cpp
  PUBLIC_DEPS vigil_engine_core opencv_core
  PRIVATE_DEPS vigil_engine_vp opencv_imgproc)
target_link_libraries(vigil_engine INTERFACE vigil_engine_calib)
