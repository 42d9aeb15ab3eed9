# The workstation: `vigil`. Wiring only (window, threads, settings, options); the widgets
# live in widgets/, the devices in hw/, the algorithms in engine/.
# vigil_gui holds everything but main() so that tests can build the main window. Its rooms are
# folders (station/, analysis/, window/; start-up at the top) included by their path from
# here ("window/main_window.h"); the other roles' screens are libraries of their own
# (commissioning/, login/, review/) over what they share (station_files/).

set(CMAKE_AUTOMOC ON)

vigil_add_library(vigil_gui
  SOURCES
    # Start-up: the options, the checks before a window opens, the language, --screenshot,
    # the signals that end the session, and the wiring of the rooms (workstation).
    command_line.h command_line.cpp
    quit_on_signal.h quit_on_signal.cpp
    screenshot_run.h screenshot_run.cpp
    startup_checks.h startup_checks.cpp
    translations.h translations.cpp
    workstation.h workstation.cpp
    # station/: the live station's threads (capture, previews, live maps, the picture's
    # studies, the zone watch).
    station/camera_previews.h station/camera_previews.cpp
    station/capture_worker.h station/capture_worker.cpp
    station/frame_studies.h station/frame_studies.cpp
    station/live_maps.h station/live_maps.cpp
    station/live_station.h station/live_station.cpp
    station/zone_watch.h station/zone_watch.cpp
    # analysis/: Illuminate & analyse, its controller, the incident it raises, its 3D dock.
    analysis/analysis_cloud_dock.h analysis/analysis_cloud_dock.cpp
    analysis/analysis_controller.h analysis/analysis_controller.cpp
    analysis/analysis_run.h analysis/analysis_run.cpp
    analysis/analysis_scene.h analysis/analysis_scene.cpp
    analysis/incident_recorder.h analysis/incident_recorder.cpp
    # window/: the main window and its parts (overlays, text size, status fields, camera
    # switcher, live normals dock, device names as shown).
    window/camera_switcher.h window/camera_switcher.cpp
    window/display_name.h window/display_name.cpp
    window/live_normals_dock.h window/live_normals_dock.cpp
    window/main_window.h window/main_window.cpp
    window/scene_overlays.h window/scene_overlays.cpp
    window/status_fields.h window/status_fields.cpp
    window/text_size.h window/text_size.cpp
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
