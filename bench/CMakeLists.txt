# Google Benchmark programs; results are written into docs/benchmarks.md by bench/run_benchmarks.sh.
add_executable(bench_engine bench_engine.cpp sheared_box.cpp)
target_link_libraries(bench_engine PRIVATE meniscus::dem benchmark::benchmark OpenMP::OpenMP_CXX meniscus_warnings)
# The selection benchmark instantiates the engine template directly (a private header).
target_include_directories(bench_engine PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../core/dem/src)
target_compile_options(bench_engine PRIVATE -O3)
target_link_libraries(bench_engine PRIVATE meniscus_dem_floating_point)

# Two threads against one in paired bursts (bench/thread_pairs.cpp): the ratio on a drifting VM.
add_executable(thread_pairs thread_pairs.cpp sheared_box.cpp)
target_link_libraries(thread_pairs PRIVATE meniscus::dem CLI11::CLI11 meniscus_warnings)
target_compile_options(thread_pairs PRIVATE -O3)
target_link_libraries(thread_pairs PRIVATE meniscus_dem_floating_point)

# Cost per particle-step at the four sizes in interleaved bursts (bench/size_rounds.cpp).
add_executable(size_rounds size_rounds.cpp sheared_box.cpp)
target_link_libraries(size_rounds PRIVATE meniscus::dem CLI11::CLI11 meniscus_warnings)
target_compile_options(size_rounds PRIVATE -O3)
target_link_libraries(size_rounds PRIVATE meniscus_dem_floating_point)

# The barrier cost of a two-thread team and the speedup it leaves (bench/barrier_floor.cpp).
add_executable(barrier_floor barrier_floor.cpp)
target_link_libraries(barrier_floor PRIVATE OpenMP::OpenMP_CXX CLI11::CLI11 meniscus_warnings)
target_compile_options(barrier_floor PRIVATE -O2)

# Concurrent clients on meniscusd's bus with CURVE on (bench/bus_load.sh runs it beside an
# acquisition stream).
if(TARGET meniscus::bus AND TARGET meniscus::scene)
  add_executable(bus_load bus_load.cpp)
  target_link_libraries(bus_load PRIVATE meniscus::bus meniscus::scene CLI11::CLI11 Threads::Threads
    meniscus_warnings)
endif()
