# Named incidents_* so that `ctest -R incidents` runs them with the CLI tests.
vigil_add_test(engine incidents_store SOURCES tst_incident_store.cpp incident_fixture.cpp
               DEPS vigil_engine SQLite::SQLite3)
vigil_add_test(engine incidents_export SOURCES tst_evidence_export.cpp incident_fixture.cpp
               DEPS vigil_engine SQLite::SQLite3)
