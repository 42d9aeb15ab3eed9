# The danger zones' alarms: their status line and list.
vigil_add_library(vigil_widgets_alarms
  SOURCES include/vigil/widgets/alarms/zone_alarm_list.h zone_alarm_list.cpp
  PUBLIC_DEPS Qt6::Widgets
  PRIVATE_DEPS vigil_widgets_common)
set_target_properties(vigil_widgets_alarms PROPERTIES AUTOMOC ON)
