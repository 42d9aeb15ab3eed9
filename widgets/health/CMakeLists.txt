# The cameras' health (hw::MonitoredCamera's records) shown as a table and as the tiles'
# health line. Its own library: only it needs the devices' headers.
vigil_add_library(vigil_widgets_health
  SOURCES
    include/vigil/widgets/health/camera_health_table.h camera_health_table.cpp
  PUBLIC_DEPS vigil_hw_devices Qt6::Widgets)
set_target_properties(vigil_widgets_health PROPERTIES AUTOMOC ON)
