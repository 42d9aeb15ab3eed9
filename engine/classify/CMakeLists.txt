# The knife / umbrella / uncertain verdict from the shapes inside an operator's rectangle, and
# the tree classifier from an item's characteristics to its object class and functionality.
vigil_add_library(vigil_engine_classify
  SOURCES verdict.cpp region_analysis.cpp object_classifier.cpp item_depth.cpp
  PUBLIC_DEPS vigil_engine_shape vigil_engine_photometric vigil_engine_geometry vigil_engine_core opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_ml)
target_link_libraries(vigil_engine INTERFACE vigil_engine_classify)
