# Decorations over the camera picture (MeshLab-style): normals as needles, vanishing points,
# colour clusters and danger zones, drawn from the engine's results.
vigil_add_library(vigil_widgets_overlays
  SOURCES
    include/vigil/widgets/overlays/needle_overlay.h needle_overlay.cpp
    include/vigil/widgets/overlays/vp_overlay.h vp_overlay.cpp
    include/vigil/widgets/overlays/cluster_overlay.h cluster_overlay.cpp
    include/vigil/widgets/overlays/zone_overlay.h zone_overlay.cpp
  PUBLIC_DEPS vigil_widgets_camera vigil_engine_photometric vigil_engine_vp vigil_engine_segment
  PRIVATE_DEPS vigil_widgets_common)
set_target_properties(vigil_widgets_overlays PROPERTIES AUTOMOC ON)
