# widgets/: reusable Qt widgets that show things (engine results, camera frames, device
# states). They compute nothing: algorithms live in engine/, devices in hw/.
# One folder per concern: common/ (conversion, theme, display helpers), camera/ (the
# picture), tools/ (QGIS-style tools of the camera view: the ROI), overlays/ (MeshLab-style
# decorations over the picture: needles, VPs, clusters, danger zones), alarms/ (the zone
# alarms' status and list), analysis/ (normal maps, verdict, its charts as the engine gives
# them), station/ (the rig's devices).

vigil_add_library(vigil_widgets
  SOURCES
    include/vigil/widgets/camera_tool.h
    include/vigil/widgets/camera_view.h camera/camera_view.cpp
    include/vigil/widgets/camera_strip.h camera/camera_strip.cpp
    include/vigil/widgets/roi_tool.h tools/roi_tool.cpp
    include/vigil/widgets/camera_overlay.h
    include/vigil/widgets/needle_overlay.h overlays/needle_overlay.cpp
    include/vigil/widgets/vp_overlay.h overlays/vp_overlay.cpp
    include/vigil/widgets/cluster_overlay.h overlays/cluster_overlay.cpp
    include/vigil/widgets/zone_overlay.h overlays/zone_overlay.cpp
    include/vigil/widgets/zone_alarm_list.h alarms/zone_alarm_list.cpp
    include/vigil/widgets/settings_entry.h
    include/vigil/widgets/dark_theme.h common/dark_theme.cpp
    include/vigil/widgets/headline_label.h common/headline_label.cpp
    include/vigil/widgets/shown_text.h common/shown_text.cpp
    include/vigil/widgets/false_colour.h common/false_colour.cpp
    include/vigil/widgets/normal_map_view.h analysis/normal_map_view.cpp
    include/vigil/widgets/verdict_panel.h analysis/verdict_panel.cpp
    include/vigil/widgets/verdict_wording.h analysis/verdict_wording.cpp
    include/vigil/widgets/chart_style.h analysis/chart_style.cpp
    include/vigil/widgets/distance_chart.h analysis/distance_chart.cpp
    include/vigil/widgets/profile_chart.h analysis/profile_chart.cpp
    include/vigil/widgets/frame_rate_meter.h common/frame_rate_meter.cpp
    include/vigil/widgets/image_conversion.h common/image_conversion.cpp
    include/vigil/widgets/light_panel.h station/light_panel.cpp
    include/vigil/widgets/station_panel.h station/station_panel.cpp
  PUBLIC_DEPS Qt6::Widgets Qt6::Charts opencv_core vigil_engine_photometric vigil_engine_vp
              vigil_engine_segment vigil_engine_record
  PRIVATE_DEPS vigil_engine_core)
set_target_properties(vigil_widgets PROPERTIES AUTOMOC ON)

add_subdirectory(review)
add_subdirectory(commissioning)
add_subdirectory(health)
add_subdirectory(depth)
