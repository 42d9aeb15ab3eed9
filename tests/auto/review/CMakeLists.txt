# The review screen (app/gui/review): the paged incident model, the review window.
vigil_add_test(review incident_table_model SOURCES tst_incident_table_model.cpp
               DEPS vigil_gui_review vigil_qt_test_support Qt6::Test QT TIMEOUT 600)
vigil_add_test(review review_window SOURCES tst_review_window.cpp
               DEPS vigil_gui_review vigil_app_common vigil_qt_test_support Qt6::Test QT TIMEOUT 300)
vigil_add_test(review session SOURCES tst_session.cpp
               DEPS vigil_gui_login vigil_qt_test_support Qt6::Test QT TIMEOUT 300)
vigil_add_test(review incident_report SOURCES tst_incident_report.cpp
               DEPS vigil_report vigil_app_common vigil_qt_test_support QT TIMEOUT 120)
