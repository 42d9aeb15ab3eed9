# The supervisor's review screen: incident filters and the incident view. They show what
# the app read from the incident log; they never open it themselves.
vigil_add_library(vigil_widgets_review
  SOURCES
    include/vigil/widgets/review/incident_filter_bar.h incident_filter_bar.cpp
    include/vigil/widgets/review/incident_view.h incident_view.cpp
  PUBLIC_DEPS vigil_widgets_analysis vigil_widgets_common vigil_engine_incidents)
set_target_properties(vigil_widgets_review PROPERTIES AUTOMOC ON)
