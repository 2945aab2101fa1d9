# The twin: matching experiment steady states to simulations, interpolation with the fitted laws,
# comparisons with uncertainties, auto-simulation scenes and the data behind the report figures.
# Pure library: no daemon, no SQLite, no ZeroMQ (protobuf only for the Scene it builds).
add_library(meniscus_twin
  src/steady_point.cpp
  src/law_interpolation.cpp
  src/comparator.cpp
  src/auto_scene.cpp
  src/report_data.cpp)
add_library(meniscus::twin ALIAS meniscus_twin)
target_include_directories(meniscus_twin PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(meniscus_twin
  PUBLIC meniscus::rheology meniscus::proto meniscus::common
  PRIVATE meniscus_warnings)
target_compile_features(meniscus_twin PUBLIC cxx_std_20)

# Adapter from stored rows (core/storage) to the twin's points, for the daemon and the CLI.
if(TARGET meniscus::storage)
  add_library(meniscus_twin_store src/stored_points.cpp)
  add_library(meniscus::twin_store ALIAS meniscus_twin_store)
  target_link_libraries(meniscus_twin_store
    PUBLIC meniscus::twin meniscus::storage
    PRIVATE meniscus_warnings)
endif()
