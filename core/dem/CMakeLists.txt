# The DEM engine: grains, sheared periodic cell, neighbour search, contact law, effects,
# integrator, measurements, checkpoints. Knows no protobuf, ZeroMQ or SQLite.
meniscus_add_library(meniscus_dem STATIC ALIAS meniscus::dem INCLUDE include PRIVATE_INCLUDE src
  SOURCES src/engine_table.cpp src/neighbor_list.cpp src/packing.cpp src/restitution.cpp
  PUBLIC meniscus::common Eigen3::Eigen
  PRIVATE OpenMP::OpenMP_CXX)
# How the engine's floating point is compiled, for the engine and for whatever compiles its pair
# law again (the white-box tests, the benches):
# - no FMA contraction: the single-thread and multi-thread force paths must round identically,
#   so that results do not depend on --threads (the compiler would fuse differently in each);
# - no errno from sqrt: the engine never reads errno, and without this flag every square root in
#   the pair loop carries a compare and a branch to the library call for negative arguments;
# - no trapping math: the engine runs with floating-point traps off, and without this flag GCC
#   does not turn the batch loops' selects into masked vector code unless the target has AVX-512
#   masks (the loops stay scalar for AVX2). It changes no result: it lets the compiler evaluate
#   both sides of a select, not round differently;
# - the batch loops' `#pragma omp simd` (no OpenMP runtime needed for it).
add_library(meniscus_dem_floating_point INTERFACE)
target_compile_options(meniscus_dem_floating_point INTERFACE -ffp-contract=off -fno-math-errno
                       -fno-trapping-math -fopenmp-simd)
target_link_libraries(meniscus_dem PRIVATE meniscus_dem_floating_point)
target_compile_options(meniscus_dem PRIVATE $<$<CONFIG:Release>:-O3>)
