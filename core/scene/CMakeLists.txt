# Reading, validating and deriving a scene (protobuf JSON) into the engine's plain parameters.
add_library(meniscus_scene STATIC
  src/scene_io.cpp
  src/derive.cpp
  src/scene_bytes.cpp
)
add_library(meniscus::scene ALIAS meniscus_scene)
target_include_directories(meniscus_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(meniscus_scene PUBLIC meniscus::proto meniscus::dem meniscus::common PRIVATE meniscus_warnings)
