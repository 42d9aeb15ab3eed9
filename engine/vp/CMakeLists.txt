vigil_add_library(vigil_engine_vp
  SOURCES vp_detector.cpp station_method.cpp manhattan_method.cpp vp_metrics.cpp
          vp_ground_truth.cpp segment_refine.cpp manual_vp.cpp
          vp_bench_scenes.cpp manhattan_frame.cpp segment_join.cpp
  PUBLIC_DEPS vigil_engine_core opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs)
target_link_libraries(vigil_engine INTERFACE vigil_engine_vp)
