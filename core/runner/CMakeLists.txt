# Runs a scene from start to summary; shared by `meniscus run` and the daemon's workers.
add_library(meniscus_runner STATIC
  src/runner.cpp
  src/run_state.cpp
  src/output.cpp
  src/series.cpp
)
add_library(meniscus::runner ALIAS meniscus_runner)
target_include_directories(meniscus_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(meniscus_runner PUBLIC meniscus::proto meniscus::common
  PRIVATE meniscus::accuracy meniscus::scene meniscus::dem meniscus::rheology spdlog::spdlog meniscus_warnings)
target_compile_definitions(meniscus_runner PRIVATE MENISCUS_ENGINE_VERSION="${MENISCUS_ENGINE_VERSION}")
