# The bus: ZeroMQ framing of the meniscus.v1 messages and the client library (DEALER requests,
# one at a time or pipelined; SUB events), and the CURVE key files. Knows
# nothing of SQLite.
meniscus_add_library(meniscus_bus STATIC ALIAS meniscus::bus INCLUDE include
  SOURCES src/framing.cpp src/client.cpp src/pipeline.cpp src/curve_keys.cpp
  PUBLIC meniscus::proto cppzmq
  PRIVATE meniscus::common)
