# The technician's commissioning screens: the danger-zone editor (zones drawn and clustered
# on a still picture, checked and stored by engine/zones) and the check of the vanishing
# points against lines drawn by hand.
vigil_add_library(vigil_gui_commissioning
  SOURCES
    still_picture.h still_picture.cpp
    zone_editor.h zone_editor.cpp
    vp_check.h vp_check.cpp vp_rows.h vp_rows.cpp
    enhance_capture.h enhance_capture.cpp
    calibration_tab.h calibration_tab.cpp
    rig_checks.h rig_checks.cpp sequence_panel.h sequence_panel.cpp
    camera_lights_tab.h camera_lights_tab.cpp
    commissioning_window.h commissioning_window.cpp
    commissioning_demo.h commissioning_demo.cpp
    depth_tab.h depth_tab.cpp
    depth_scene.h depth_scene.cpp
  PUBLIC_DEPS vigil_gui_station_files vigil_widgets_commissioning vigil_widgets_camera vigil_widgets_common
              vigil_widgets_overlays vigil_widgets_tools vigil_widgets_cloud_scene vigil_engine Qt6::Widgets
              Qt6::Concurrent
  PRIVATE_DEPS vigil_hw)
target_include_directories(vigil_gui_commissioning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(vigil_gui_commissioning PROPERTIES AUTOMOC ON)
# The Depth tab draws in 3D when the VTK view was built (widgets/depth).
if(TARGET vigil_widgets_cloud3d)
  target_link_libraries(vigil_gui_commissioning PUBLIC vigil_widgets_cloud3d)
  target_compile_definitions(vigil_gui_commissioning PRIVATE VIGIL_HAVE_CLOUD_VIEW)
endif()
