# Tests of the workstation: its options, the main window (settings round trip, what it shows)
# and the built `vigil` executable run as a user would (--version, --screenshot).
# Every test runs offscreen and with its own settings folder, never the user's.

vigil_add_test(gui command_line SOURCES tst_command_line.cpp DEPS vigil_gui QT)
vigil_add_test(gui station_document SOURCES tst_station_document.cpp DEPS vigil_gui_station_files Qt6::Test QT)
vigil_add_test(gui main_window SOURCES tst_main_window.cpp
               DEPS vigil_gui vigil_qt_test_support Qt6::Test QT)
vigil_add_test(gui screenshot_run SOURCES tst_screenshot_run.cpp
               DEPS vigil_gui vigil_qt_test_support Qt6::Test QT)
vigil_add_test(gui live_station SOURCES tst_live_station.cpp
               DEPS vigil_gui vigil_qt_test_support QT TIMEOUT 120)

# The executable's own behaviour: a dedicated main takes the path of `vigil`.
add_executable(tst_gui_app tst_app.cpp)
target_link_libraries(tst_gui_app PRIVATE GTest::gtest Qt6::Gui vigil_engine_core)
vigil_warnings(tst_gui_app)
add_dependencies(tst_gui_app vigil)
add_test(NAME gui/app COMMAND tst_gui_app $<TARGET_FILE:vigil>)
set_tests_properties(gui/app PROPERTIES TIMEOUT 180 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
vigil_add_test(gui analysis_run SOURCES tst_analysis_run.cpp
               DEPS vigil_gui vigil_qt_test_support Qt6::Test QT TIMEOUT 180)
# The mouse helper of the widget tests (clicks in image coordinates).
target_include_directories(tst_gui_analysis_run PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../widgets/support)
vigil_add_test(gui depth_analysis SOURCES tst_depth_analysis.cpp
               DEPS vigil_gui vigil_qt_test_support Qt6::Test QT TIMEOUT 180)
# The operator's 3D dock: offscreen (its scene and texts), and under Xvfb with the view drawing.
vigil_add_test(gui depth_dock SOURCES tst_depth_dock.cpp
               DEPS vigil_gui vigil_qt_test_support Qt6::Test QT TIMEOUT 180)
find_program(XVFB_RUN xvfb-run)
if(TARGET vigil_widgets_cloud3d AND XVFB_RUN)
  add_test(NAME gui/depth_dock_xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:tst_gui_depth_dock>)
  set_tests_properties(gui/depth_dock_xvfb PROPERTIES TIMEOUT 180 ENVIRONMENT
    "QT_QPA_PLATFORM=xcb;XDG_DATA_HOME=${CMAKE_BINARY_DIR}/test-data/gui_depth_dock_xvfb;VIGIL_DEPTH_DOCK_SCREENSHOT=${CMAKE_CURRENT_BINARY_DIR}/depth_dock.png")
endif()
vigil_add_test(gui live_maps SOURCES tst_live_maps.cpp
               DEPS vigil_gui vigil_qt_test_support Qt6::Test QT TIMEOUT 180)
vigil_add_test(gui incident_recorder SOURCES tst_incident_recorder.cpp
               DEPS vigil_gui vigil_qt_test_support vigil_test_pg Qt6::Test QT TIMEOUT 180)
vigil_add_test(gui scene_overlays SOURCES tst_scene_overlays.cpp
               DEPS vigil_gui vigil_qt_test_support Qt6::Test QT TIMEOUT 180)
vigil_add_test(gui zone_editor SOURCES tst_zone_editor.cpp
               DEPS vigil_gui_commissioning vigil_qt_test_support Qt6::Test QT TIMEOUT 120)
vigil_add_test(gui calibration_tab SOURCES tst_calibration_tab.cpp
               DEPS vigil_gui_commissioning vigil_hw vigil_qt_test_support Qt6::Test opencv_imgcodecs QT TIMEOUT 120)
target_include_directories(tst_gui_calibration_tab PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../widgets/support)
vigil_add_test(gui camera_lights_tab SOURCES tst_camera_lights_tab.cpp
               DEPS vigil_gui_commissioning vigil_hw vigil_qt_test_support Qt6::Test QT TIMEOUT 180)
vigil_add_test(gui vp_check SOURCES tst_vp_check.cpp
               DEPS vigil_gui_commissioning vigil_hw vigil_qt_test_support Qt6::Test QT TIMEOUT 120)
vigil_add_test(gui camera_switch SOURCES tst_camera_switch.cpp
               DEPS vigil_gui vigil_qt_test_support Qt6::Test QT TIMEOUT 180)
vigil_add_test(gui layout_and_keys SOURCES tst_layout_and_keys.cpp
               DEPS vigil_gui vigil_qt_test_support Qt6::Test QT)
# Timed runs of the whole workstation: alone, so that another test's load neither starves the
# idle-priority studies thread nor shows up in the latency figures.
set_tests_properties(gui/scene_overlays PROPERTIES RUN_SERIAL TRUE)

# French complete: no tr() string of the workstation without a translation.
add_test(NAME gui/french_complete
         COMMAND ${CMAKE_COMMAND} -DLUPDATE=$<TARGET_FILE:Qt6::lupdate>
                 -DPROJECT=${PROJECT_BINARY_DIR}/app/gui/.lupdate/vigil_project.cmake
                 -DGENERATOR=${Qt6LinguistTools_DIR}/GenerateLUpdateProject.cmake
                 -DTS=${PROJECT_SOURCE_DIR}/translations/vigil_fr.ts
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/french_complete
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/french_complete.cmake)
# Issue 17: a corrupt settings file set aside, no writable data folder named.
vigil_add_test(gui startup_checks SOURCES tst_startup_checks.cpp
               DEPS vigil_gui vigil_qt_test_support QT)
# The commissioning tabs in English and French, saved as pictures ($VIGIL_SCREENSHOT_DIR).
vigil_add_test(gui commissioning_screens SOURCES tst_commissioning_screens.cpp
               DEPS vigil_gui vigil_gui_commissioning vigil_hw vigil_qt_test_support Qt6::Test QT TIMEOUT 180)
target_include_directories(tst_gui_commissioning_screens PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../widgets/support)
qt_add_lrelease(tst_gui_commissioning_screens TS_FILES ${PROJECT_SOURCE_DIR}/translations/vigil_fr.ts
                NO_GLOBAL_TARGET QM_FILES_OUTPUT_VARIABLE commissioning_screens_qm)
qt_add_resources(tst_gui_commissioning_screens commissioning_screens_i18n PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR}
                 FILES ${commissioning_screens_qm})
# The commissioning Depth tab: offscreen (the planes and the VP check as text), and under Xvfb
# (xcb, Mesa) with the 3D view drawing.
if(TARGET vigil_engine_planes)
  vigil_add_test(gui depth_tab SOURCES tst_depth_tab.cpp
                 DEPS vigil_gui_commissioning vigil_hw vigil_qt_test_support QT TIMEOUT 180)
  find_program(XVFB_RUN xvfb-run)
  if(TARGET vigil_widgets_cloud3d AND XVFB_RUN)
    add_test(NAME gui/depth_tab_xvfb
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:tst_gui_depth_tab>)
    set_tests_properties(gui/depth_tab_xvfb PROPERTIES TIMEOUT 180 ENVIRONMENT
      "QT_QPA_PLATFORM=xcb;XDG_DATA_HOME=${CMAKE_BINARY_DIR}/test-data/gui_depth_tab_xvfb;VIGIL_DEPTH_SCREENSHOT=${CMAKE_CURRENT_BINARY_DIR}/depth_tab.png")
  endif()
endif()

# An IP camera in the workstation against a real RTSP server (tests/support/rtsp_server.py):
# its tile goes red when the server dies and the camera comes back on its own.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
vigil_add_test(gui rtsp_station SOURCES tst_rtsp_station.cpp
               DEPS vigil_gui vigil_qt_test_support vigil_test_support Qt6::Test QT TIMEOUT 120)
target_include_directories(tst_gui_rtsp_station PRIVATE ${PROJECT_SOURCE_DIR}/tests/auto/hw/camera)
target_compile_definitions(tst_gui_rtsp_station PRIVATE
  VIGIL_PYTHON="${Python3_EXECUTABLE}"
  VIGIL_RTSP_SERVER="${PROJECT_SOURCE_DIR}/tests/support/rtsp_server.py")

# Issue 15, what it must show: two workstations and the review screen (three `vigil` under
# Xvfb) on one PostgreSQL server of its own; the incident raised on workstation 1 is listed
# by the review (LISTEN/NOTIFY) and every screen's picture is saved. The delay is printed,
# never asserted (the script's time-out is generous).
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN AND TARGET vigil)
  add_test(NAME gui/control_room_on_one_server
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/docs/make-control-room-screenshots.py
                   ${PROJECT_BINARY_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/control-room --timeout 150)
  set_tests_properties(gui/control_room_on_one_server PROPERTIES TIMEOUT 300)
endif()
