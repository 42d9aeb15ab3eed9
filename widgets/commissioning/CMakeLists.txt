# The technician's commissioning tools: outlining danger zones and drawing check lines for
# the vanishing points on the camera picture (they collect what the technician draws; the
# engine checks and stores the zones), and the table of the detected vanishing points.
vigil_add_library(vigil_widgets_commissioning
  SOURCES
    include/vigil/widgets/commissioning/polygon_tool.h polygon_tool.cpp
    include/vigil/widgets/commissioning/line_tool.h line_tool.cpp
    include/vigil/widgets/commissioning/ruler_tool.h ruler_tool.cpp
    include/vigil/widgets/commissioning/vp_table.h vp_table.cpp
  PUBLIC_DEPS vigil_widgets_camera)
set_target_properties(vigil_widgets_commissioning PROPERTIES AUTOMOC ON)
