# The workstation: `vigil`. Wiring only (window, threads, settings, options); the widgets
# live in widgets/, the devices in hw/, the algorithms in engine/.
# vigil_gui holds everything but main() so that tests can build the main window.

set(CMAKE_AUTOMOC ON)

vigil_add_library(vigil_gui
  SOURCES
    analysis_cloud_dock.h analysis_cloud_dock.cpp
    analysis_controller.h analysis_controller.cpp
    analysis_run.h analysis_run.cpp
    analysis_scene.h analysis_scene.cpp
    camera_previews.h camera_previews.cpp
    camera_switcher.h camera_switcher.cpp
    capture_worker.h capture_worker.cpp
    command_line.h command_line.cpp
    display_name.h display_name.cpp
    frame_studies.h frame_studies.cpp
    incident_recorder.h incident_recorder.cpp
    live_maps.h live_maps.cpp
    live_normals_dock.h live_normals_dock.cpp
    live_station.h live_station.cpp
    main_window.h main_window.cpp
    quit_on_signal.h quit_on_signal.cpp
    scene_overlays.h scene_overlays.cpp
    screenshot_run.h screenshot_run.cpp
    startup_checks.h startup_checks.cpp
    status_fields.h status_fields.cpp
    text_size.h text_size.cpp
    translations.h translations.cpp
    workstation.h workstation.cpp
    zone_watch.h zone_watch.cpp
  PUBLIC_DEPS vigil_widgets_common vigil_widgets_camera vigil_widgets_tools vigil_widgets_overlays
              vigil_widgets_alarms vigil_widgets_analysis vigil_widgets_station vigil_widgets_health
              vigil_widgets_cloud_scene vigil_hw vigil_engine vigil_gui_station_files vigil_app_common Qt6::Widgets
              Qt6::Concurrent)
# The operator's 3D dock draws when the VTK view was built (widgets/depth).
if(TARGET vigil_widgets_cloud3d)
  target_link_libraries(vigil_gui PUBLIC vigil_widgets_cloud3d)
  target_compile_definitions(vigil_gui PRIVATE VIGIL_HAVE_CLOUD_VIEW)
endif()
# The headers sit beside the sources (no public include/ for an application).
target_include_directories(vigil_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

qt_add_executable(vigil main.cpp)
target_link_libraries(vigil PRIVATE vigil_gui)
vigil_warnings(vigil)

# The French catalogue, compiled by lrelease and embedded as :/i18n/vigil_fr.qm.
# `cmake --build . --target update_translations` refreshes the .ts from the sources of
# vigil_gui and widgets/ (lupdate); fill in the French by hand afterwards.
file(GLOB_RECURSE vigil_translated_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/widgets/*.h ${PROJECT_SOURCE_DIR}/widgets/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
qt_add_translations(vigil
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/vigil_fr.ts
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none
  SOURCES ${vigil_translated_sources})
