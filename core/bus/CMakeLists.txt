# The bus: ZeroMQ framing of the meniscus.v1 messages and the client library (DEALER requests,
# one at a time or pipelined; SUB events). Knows nothing of SQLite.
add_library(meniscus_bus STATIC
  src/framing.cpp
  src/client.cpp
  src/pipeline.cpp
)
add_library(meniscus::bus ALIAS meniscus_bus)
target_include_directories(meniscus_bus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(meniscus_bus PUBLIC meniscus::proto cppzmq PRIVATE meniscus_warnings)
