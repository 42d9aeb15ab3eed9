# Tests of the widgets, on the offscreen platform (vigil_add_test ... QT). Each test makes
# the QApplication it needs with ensureApplication() (support/qt_test_application.h),
# which the GUI tests use too.

add_library(vigil_qt_test_support STATIC support/qt_test_application.cpp)
target_include_directories(vigil_qt_test_support PUBLIC support)
target_link_libraries(vigil_qt_test_support PUBLIC Qt6::Widgets)
vigil_warnings(vigil_qt_test_support)

vigil_add_test(widgets image_conversion SOURCES tst_image_conversion.cpp
               DEPS vigil_widgets_common vigil_engine_core vigil_qt_test_support QT)
vigil_add_test(widgets camera_view SOURCES tst_camera_view.cpp
               DEPS vigil_widgets_camera vigil_qt_test_support Qt6::Test QT)
vigil_add_test(widgets light_panel SOURCES tst_light_panel.cpp
               DEPS vigil_widgets_station vigil_qt_test_support Qt6::Test QT)
vigil_add_test(widgets station_panel SOURCES tst_station_panel.cpp
               DEPS vigil_widgets_station vigil_qt_test_support QT)
vigil_add_test(widgets frame_rate_meter SOURCES tst_frame_rate_meter.cpp
               DEPS vigil_widgets_common)
vigil_add_test(widgets headline_label SOURCES tst_headline_label.cpp
               DEPS vigil_widgets_analysis vigil_widgets_common vigil_qt_test_support QT)
vigil_add_test(widgets dark_theme SOURCES tst_dark_theme.cpp
               DEPS vigil_widgets_common vigil_qt_test_support QT)
vigil_add_test(widgets roi_tool SOURCES tst_roi_tool.cpp support/camera_tool_driver.h
               DEPS vigil_widgets_tools vigil_qt_test_support Qt6::Test QT)
vigil_add_test(widgets analysis_views SOURCES tst_analysis_views.cpp
               DEPS vigil_widgets_analysis vigil_qt_test_support QT)
vigil_add_test(widgets incident_filter_bar SOURCES tst_incident_filter_bar.cpp
               DEPS vigil_widgets_review vigil_qt_test_support Qt6::Test QT)
vigil_add_test(widgets incident_view SOURCES tst_incident_view.cpp
               DEPS vigil_widgets_review vigil_qt_test_support Qt6::Test QT)
vigil_add_test(widgets ruler_tool SOURCES tst_ruler_tool.cpp
               DEPS vigil_widgets_commissioning vigil_qt_test_support Qt6::Test QT)
vigil_add_test(widgets polygon_tool SOURCES tst_polygon_tool.cpp
               DEPS vigil_widgets_commissioning vigil_qt_test_support Qt6::Test QT)
vigil_add_test(widgets zone_views SOURCES tst_zone_views.cpp
               DEPS vigil_widgets_overlays vigil_widgets_alarms vigil_qt_test_support QT)
vigil_add_test(widgets camera_strip SOURCES tst_camera_strip.cpp
               DEPS vigil_widgets_camera vigil_qt_test_support Qt6::Test QT)
vigil_add_test(widgets camera_health_table SOURCES tst_camera_health_table.cpp
               DEPS vigil_widgets_health vigil_qt_test_support QT)

# The VTK 3D view needs a real OpenGL context: under Xvfb (Mesa), on the xcb platform.
find_program(XVFB_RUN xvfb-run)
if(TARGET vigil_widgets_cloud3d AND XVFB_RUN)
  add_executable(tst_widgets_cloud_view_3d tst_cloud_view_3d.cpp)
  target_link_libraries(tst_widgets_cloud_view_3d PRIVATE vigil_widgets_cloud3d vigil_qt_test_support
                        vigil_test_support GTest::gtest)
  vigil_warnings(tst_widgets_cloud_view_3d)
  add_test(NAME widgets/cloud_view_3d
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:tst_widgets_cloud_view_3d>)
  set_tests_properties(widgets/cloud_view_3d PROPERTIES TIMEOUT 120 ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endif()
