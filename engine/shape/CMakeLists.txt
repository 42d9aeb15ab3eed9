# Shape recognition: the item inside a loose rectangle, the thesis's templates at its axis and
# size, the distance d and a curvature fit across the axis.
vigil_add_library(vigil_engine_shape
  SOURCES item_region.cpp shape_fit.cpp
  PUBLIC_DEPS vigil_engine_photometric opencv_core
  PRIVATE_DEPS opencv_imgproc)
target_link_libraries(vigil_engine INTERFACE vigil_engine_shape)
