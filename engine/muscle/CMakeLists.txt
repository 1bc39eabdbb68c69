# engine/muscle: Hill-type muscle-tendon units, geometry, the 20-muscle set, bench protocols.
# (The cat's muscle numbers live in configs/models/cat.yaml only.)
felis_library(felis_muscle
  SOURCES
    curves.cpp
    mtu.cpp
    geometry.cpp
    muscle_set.cpp
    bench_protocol.cpp
  DEPS)

felis_test(muscle_curves_test SOURCES curves_test.cpp DEPS felis_muscle)
felis_test(muscle_mtu_test SOURCES mtu_test.cpp DEPS felis_muscle)
felis_test(muscle_geometry_test SOURCES geometry_test.cpp DEPS felis_muscle)
felis_test(muscle_set_test SOURCES muscle_set_test.cpp DEPS felis_muscle)
felis_test(muscle_bench_protocol_test SOURCES bench_protocol_test.cpp DEPS felis_muscle)

if(FELIS_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(muscle_bench mtu_bench.cpp)
  target_compile_options(muscle_bench PRIVATE ${FELIS_WARNINGS})
  target_link_libraries(muscle_bench PRIVATE felis_muscle benchmark::benchmark)
endif()
