vigil_add_test(engine incident_store SOURCES tst_incident_store.cpp incident_fixture.cpp
               DEPS vigil_engine SQLite::SQLite3)
vigil_add_test(engine evidence_export SOURCES tst_evidence_export.cpp incident_fixture.cpp
               DEPS vigil_engine SQLite::SQLite3)
