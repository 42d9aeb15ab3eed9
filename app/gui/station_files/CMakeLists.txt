# The per-camera files that the operator's workstation reads and the technician's
# commissioning writes (danger zones, VP check logs, the station configuration open for
# editing): below both, so that the operator's library never builds on the technician's.
vigil_add_library(vigil_gui_station_files
  SOURCES zones_file.h zones_file.cpp station_choice.h station_choice.cpp station_document.h station_document.cpp
          open_station.h open_station.cpp
  PUBLIC_DEPS vigil_engine vigil_hw Qt6::Widgets)
target_include_directories(vigil_gui_station_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(vigil_gui_station_files PROPERTIES AUTOMOC ON)
