# Generated C++ for the bus, scene and result schemas (package meniscus.v1).
set(MENISCUS_PROTOS
  ${CMAKE_CURRENT_SOURCE_DIR}/meniscus/v1/access.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/meniscus/v1/scene.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/meniscus/v1/result.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/meniscus/v1/lab.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/meniscus/v1/twin.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/meniscus/v1/accuracy.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/meniscus/v1/campaign.proto
  ${CMAKE_CURRENT_SOURCE_DIR}/meniscus/v1/morphology.proto
)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/meniscus/v1/bus.proto)
  list(APPEND MENISCUS_PROTOS ${CMAKE_CURRENT_SOURCE_DIR}/meniscus/v1/bus.proto
    ${CMAKE_CURRENT_SOURCE_DIR}/meniscus/v1/executor.proto)
endif()

add_library(meniscus_proto STATIC)
add_library(meniscus::proto ALIAS meniscus_proto)
# src/json.cpp: the one JSON mapping (options) every reader and writer of these messages uses;
# src/roles.cpp: the names of the client-key roles.
target_sources(meniscus_proto PRIVATE ${MENISCUS_PROTOS} src/json.cpp src/roles.cpp)
target_link_libraries(meniscus_proto PUBLIC protobuf::libprotobuf)
target_include_directories(meniscus_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/include)
protobuf_generate(TARGET meniscus_proto LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
