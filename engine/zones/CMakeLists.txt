# Danger zones (SPEC.md "Segmentation"): painted polygons and labelled colour clusters per
# camera (JSON), and their occupancy by moving people (background subtraction, foot points,
# hysteresis) raising alarm events.
vigil_add_library(vigil_engine_zones
  SOURCES zone.cpp zone_file.cpp occupancy.cpp
  PUBLIC_DEPS vigil_engine_core opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_video nlohmann_json::nlohmann_json)
target_link_libraries(vigil_engine INTERFACE vigil_engine_zones)
