# An analysis as the engine gives it: the normal maps, the verdict panel with its wording
# and its charts (template distances, the profile across the item).
vigil_add_library(vigil_widgets_analysis
  SOURCES
    include/vigil/widgets/analysis/normal_map_view.h normal_map_view.cpp
    include/vigil/widgets/analysis/verdict_panel.h verdict_panel.cpp
    include/vigil/widgets/analysis/verdict_wording.h verdict_wording.cpp
    include/vigil/widgets/analysis/chart_style.h chart_style.cpp
    include/vigil/widgets/analysis/distance_chart.h distance_chart.cpp
    include/vigil/widgets/analysis/profile_chart.h profile_chart.cpp
  PUBLIC_DEPS vigil_widgets_camera vigil_widgets_common Qt6::Widgets Qt6::Charts vigil_engine_photometric vigil_engine_record)
set_target_properties(vigil_widgets_analysis PROPERTIES AUTOMOC ON)
