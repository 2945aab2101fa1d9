# The DEM engine: grains, sheared periodic cell, neighbour search, contact law, effects,
# integrator, measurements, checkpoints. Knows no protobuf, ZeroMQ or SQLite.
meniscus_add_library(meniscus_dem STATIC ALIAS meniscus::dem INCLUDE include PRIVATE_INCLUDE src
  SOURCES src/engine_table.cpp src/neighbor_list.cpp src/packing.cpp src/restitution.cpp
  PUBLIC meniscus::common Eigen3::Eigen
  PRIVATE OpenMP::OpenMP_CXX)
# No FMA contraction: the single-thread and multi-thread force paths must round identically,
# so that results do not depend on --threads (the compiler would fuse differently in each).
# No errno from sqrt: the engine never reads errno, and without this flag every square root in
# the pair loop carries a compare and a branch to the library call for negative arguments.
target_compile_options(meniscus_dem PRIVATE $<$<CONFIG:Release>:-O3> -ffp-contract=off -fno-math-errno)
