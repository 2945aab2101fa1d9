# SQLite storage: RAII handles, schema and migrations, typed access, the single writer thread.
# Knows nothing of ZeroMQ; uses the protobuf messages as its record types.
add_library(meniscus_storage STATIC
  src/database.cpp
  src/schema.cpp
  src/job_store.cpp
  src/message_row.cpp
  src/twin_store.cpp
  src/writer.cpp
  src/run_store.cpp
  src/accuracy_model_store.cpp
)
add_library(meniscus::storage ALIAS meniscus_storage)
target_include_directories(meniscus_storage PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(meniscus_storage
  PUBLIC meniscus::proto PkgConfig::SQLITE3 Threads::Threads
  PRIVATE meniscus_warnings fmt::fmt)
