# The lab side of the twin, shared by `meniscus inspect`, `meniscus acquire` and meniscusd: cell and
# sample files (protobuf JSON), rheometer points completed into annular-cell readings, the
# steady state of a block (core/rheology, as for simulations), and the sha256 of an export.
add_library(meniscus_experiment STATIC
  src/lab_files.cpp
  src/annular_points.cpp
  src/block_steady_state.cpp
  src/sha256.cpp
)
add_library(meniscus::experiment ALIAS meniscus_experiment)
target_include_directories(meniscus_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(meniscus_experiment
  PUBLIC meniscus::acquisition meniscus::rheology meniscus::proto meniscus::common
  PRIVATE meniscus_warnings)
target_compile_features(meniscus_experiment PUBLIC cxx_std_20)
