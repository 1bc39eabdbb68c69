# engine/sim fitness terms (paper eqs 28-33): included from engine/sim/CMakeLists.txt.
felis_library(felis_fitness SOURCES ${CMAKE_CURRENT_LIST_DIR}/fitness.cpp)
felis_test(felis_fitness_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/fitness_test.cpp DEPS felis_fitness)
