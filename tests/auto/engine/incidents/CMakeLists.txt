# Named incidents_* so that `ctest -R incidents` runs them with the CLI tests. The store and
# export suites run against both backends (SQLite, and a PostgreSQL server of their own).
vigil_add_test(engine incidents_store SOURCES tst_incident_store.cpp incident_fixture.cpp
               DEPS vigil_engine SQLite::SQLite3 PkgConfig::LIBPQ vigil_test_pg)
vigil_add_test(engine incidents_export SOURCES tst_evidence_export.cpp incident_fixture.cpp
               DEPS vigil_engine SQLite::SQLite3 PkgConfig::LIBPQ vigil_test_pg)
vigil_add_test(engine incidents_server SOURCES tst_incident_store_server.cpp incident_fixture.cpp
               DEPS vigil_engine SQLite::SQLite3 PkgConfig::LIBPQ vigil_test_pg)
vigil_add_test(engine incidents_key_rotation SOURCES tst_station_key_rotation.cpp incident_fixture.cpp
               DEPS vigil_engine SQLite::SQLite3 PkgConfig::LIBPQ vigil_test_pg)
