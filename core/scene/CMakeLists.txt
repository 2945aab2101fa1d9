# Reading, validating and deriving a scene (protobuf JSON) into the engine's plain parameters, and
# the step counts a scene needs against a limit. nlohmann-json checks the JSON grammar strictly
# (protobuf's parser accepts trailing commas and repeated keys) and says where the text is wrong.
meniscus_add_library(meniscus_scene STATIC ALIAS meniscus::scene INCLUDE include
  SOURCES src/scene_io.cpp src/derive.cpp src/scene_bytes.cpp src/step_limits.cpp
          src/strict_json.cpp
  PUBLIC meniscus::proto meniscus::dem meniscus::common
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
