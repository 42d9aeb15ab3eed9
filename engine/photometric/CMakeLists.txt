# Photometric stereo: two-light (thesis ch. 6) and Woodham least squares, near and distant
# lights, validity masks.
vigil_add_library(vigil_engine_photometric
  SOURCES luminance.cpp light_rise.cpp normal_map.cpp photometric_stereo.cpp photometric_files.cpp diligent_dataset.cpp
  PUBLIC_DEPS vigil_engine_core opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs)
# The per-pixel loops are written to be auto-vectorised.
set_source_files_properties(photometric_stereo.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")
target_link_libraries(vigil_engine INTERFACE vigil_engine_photometric)
