# Segmentation (SPEC.md "Segmentation"): fuzzy C-means on the colour histogram with an
# automatic cluster count, and ImageJ's 16 automatic thresholds.
vigil_add_library(vigil_engine_segment
  SOURCES colour_histogram.cpp fuzzy_cmeans.cpp fcm_kernel.cpp cluster_count.cpp auto_threshold.cpp histogram_peaks.cpp
  PUBLIC_DEPS vigil_engine_core opencv_core
  PRIVATE_DEPS opencv_imgproc)
target_link_libraries(vigil_engine INTERFACE vigil_engine_segment)
