# The review screen (app/gui/review): the paged incident model, the review window.
vigil_add_test(review incident_table_model SOURCES tst_incident_table_model.cpp
               DEPS vigil_gui_review vigil_qt_test_support Qt6::Test QT TIMEOUT 600)
vigil_add_test(review review_window SOURCES tst_review_window.cpp
               DEPS vigil_gui_review vigil_app_common vigil_qt_test_support vigil_test_pg Qt6::Test QT TIMEOUT 300)
vigil_add_test(review session SOURCES tst_session.cpp
               DEPS vigil_gui_login vigil_qt_test_support vigil_test_pg Qt6::Test QT TIMEOUT 300)
vigil_add_test(review session_lock SOURCES tst_session_lock.cpp
               DEPS vigil_gui_login vigil_qt_test_support Qt6::Test QT TIMEOUT 180)
vigil_add_test(review hostile_screens SOURCES tst_hostile_screens.cpp
               DEPS vigil_gui vigil_gui_review vigil_report vigil_app_common vigil_qt_test_support Qt6::Test QT TIMEOUT 300)
vigil_add_test(review incident_report SOURCES tst_incident_report.cpp
               DEPS vigil_report vigil_app_common vigil_qt_test_support QT TIMEOUT 120)
# The reader's language: the French catalogue embedded as the workstation embeds it.
vigil_add_test(review reader_language SOURCES tst_reader_language.cpp
               DEPS vigil_gui vigil_gui_review vigil_hw vigil_qt_test_support Qt6::Test QT TIMEOUT 180)
qt_add_lrelease(tst_review_reader_language TS_FILES ${PROJECT_SOURCE_DIR}/translations/vigil_fr.ts
                NO_GLOBAL_TARGET QM_FILES_OUTPUT_VARIABLE reader_language_qm)
qt_add_resources(tst_review_reader_language reader_language_i18n PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR}
                 FILES ${reader_language_qm})
