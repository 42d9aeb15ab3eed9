# The supervisor's review screen: the paged incident model and the review window. Wiring
# only: the widgets come from widgets/review, the report from app/report, the data from
# the store (engine/incidents).
vigil_add_library(vigil_gui_review
  SOURCES
    incident_table_model.h incident_table_model.cpp
    review_window.h review_window.cpp review_key_rotation.cpp
  PUBLIC_DEPS vigil_widgets_review vigil_report vigil_engine_incidents Qt6::Widgets Qt6::Concurrent)
set_target_properties(vigil_gui_review PROPERTIES AUTOMOC ON)
target_include_directories(vigil_gui_review PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
