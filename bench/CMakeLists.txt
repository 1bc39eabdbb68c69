# bench: Google Benchmark timings of the physics step and of the walking cat's parts
# (docs/performance.md). Built when FELIS_BUILD_BENCH is ON (the top level has done
# find_package(benchmark)).
# Run: build/bench/felis_benchmarks  (from anywhere: the config paths are absolute).
add_executable(felis_benchmarks body_step_benchmark.cpp walk_parts_benchmark.cpp)
target_compile_options(felis_benchmarks PRIVATE ${FELIS_WARNINGS})
target_link_libraries(felis_benchmarks PRIVATE felis_scenarios benchmark::benchmark
                                               benchmark::benchmark_main)
target_compile_definitions(felis_benchmarks PRIVATE FELIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
