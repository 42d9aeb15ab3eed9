# The rig's devices: the lights and the station's panel.
vigil_add_library(vigil_widgets_station
  SOURCES
    include/vigil/widgets/station/light_panel.h light_panel.cpp
    include/vigil/widgets/station/station_panel.h station_panel.cpp
  PUBLIC_DEPS Qt6::Widgets
  PRIVATE_DEPS vigil_widgets_common)
set_target_properties(vigil_widgets_station PROPERTIES AUTOMOC ON)
