# The camera view's tools (QGIS-style map tools): the region of interest.
vigil_add_library(vigil_widgets_tools
  SOURCES include/vigil/widgets/tools/roi_tool.h roi_tool.cpp
  PUBLIC_DEPS vigil_widgets_camera vigil_widgets_common)
set_target_properties(vigil_widgets_tools PROPERTIES AUTOMOC ON)
