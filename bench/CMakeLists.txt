# Google Benchmark programs; results are written into docs/benchmarks.md by bench/run_benchmarks.sh.
add_executable(bench_engine bench_engine.cpp sheared_box.cpp)
target_link_libraries(bench_engine PRIVATE meniscus::dem benchmark::benchmark meniscus_warnings)
