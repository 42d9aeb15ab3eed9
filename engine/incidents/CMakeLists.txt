# The incident log: SQLite or PostgreSQL store with hashed evidence, hash-chained audit
# trail, users and roles (Argon2id), retention, signed evidence export and verification
# (libsodium; SHA-256 from OpenSSL's libcrypto, which uses the CPU's SHA instructions).
vigil_add_library(vigil_engine_incidents
  SOURCES incident.cpp incident_store.cpp incident_records.cpp schema.cpp sqlite_db.cpp db.cpp
          sqlite_backend.cpp pg_backend.cpp pg_schema.cpp canonical.cpp sha256.cpp
          station_key.cpp key_rotation.cpp evidence_export.cpp utc_time.cpp migrate.cpp spool.cpp change_listener.cpp
  PUBLIC_DEPS vigil_engine_core opencv_core
  PRIVATE_DEPS opencv_imgcodecs SQLite::SQLite3 PkgConfig::SODIUM OpenSSL::Crypto PkgConfig::LIBPQ nlohmann_json::nlohmann_json)
target_link_libraries(vigil_engine INTERFACE vigil_engine_incidents)
