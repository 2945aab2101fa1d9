# SQLite storage: RAII handles, schema and migrations, typed access, the single writer thread.
# Knows nothing of ZeroMQ; uses the protobuf messages as its record types.
meniscus_add_library(meniscus_storage STATIC ALIAS meniscus::storage INCLUDE include
  SOURCES
    src/database.cpp
    src/schema.cpp
    src/job_store.cpp
    src/message_row.cpp
    src/twin_store.cpp
    src/writer.cpp
    src/run_store.cpp
    src/accuracy_model_store.cpp
    src/campaign_store.cpp
    src/calibration_store.cpp
    src/key_store.cpp
    src/tomography_store.cpp
  PUBLIC meniscus::proto PkgConfig::SQLITE3 Threads::Threads
  PRIVATE fmt::fmt)
