# Reading, validating and deriving a scene (protobuf JSON) into the engine's plain parameters.
meniscus_add_library(meniscus_scene STATIC ALIAS meniscus::scene INCLUDE include
  SOURCES src/scene_io.cpp src/derive.cpp src/scene_bytes.cpp
  PUBLIC meniscus::proto meniscus::dem meniscus::common)
