# The lab side of the twin, shared by `meniscus inspect`, `meniscus acquire` and meniscusd: cell and
# sample files (protobuf JSON), rheometer points completed into annular-cell readings, the
# steady state of a block (core/rheology, as for simulations), and the sha256 of an export
# (libsodium).
meniscus_add_library(meniscus_experiment STATIC ALIAS meniscus::experiment INCLUDE include
  SOURCES src/lab_files.cpp src/annular_points.cpp src/block_steady_state.cpp src/systematic_budget.cpp
  src/sha256.cpp
  PUBLIC meniscus::acquisition meniscus::rheology meniscus::proto meniscus::common
  PRIVATE PkgConfig::SODIUM)
