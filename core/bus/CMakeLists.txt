# The bus: ZeroMQ framing of the meniscus.v1 messages and the client library (DEALER requests,
# one at a time or pipelined; SUB events). Knows nothing of SQLite.
meniscus_add_library(meniscus_bus STATIC ALIAS meniscus::bus INCLUDE include
  SOURCES src/framing.cpp src/client.cpp src/pipeline.cpp
  PUBLIC meniscus::proto cppzmq)
