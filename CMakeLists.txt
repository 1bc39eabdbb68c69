cmake_minimum_required(VERSION 3.20)
project(felis VERSION 0.1.0 LANGUAGES CXX)

# felis: a neuromechanical simulator of a walking cat (see README.md).
# Layers: README.md, "Where things are". Only engine/body includes Bullet, only scenarios (and the
# python bindings) yaml-cpp, only render GL, only engine/optimize pagmo.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FELIS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FELIS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FELIS_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(FELIS_BUILD_PYTHON "Build the Python module felis (pybind11) into build/python/" ON)

include(cmake/felis_helpers.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Bullet: the double-precision build, linked in engine/body only (see engine/body/CMakeLists.txt).
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

if(FELIS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(engine/common)
add_subdirectory(engine/muscle)
add_subdirectory(engine/neural)
add_subdirectory(engine/reflex)
add_subdirectory(engine/body)
add_subdirectory(engine/sim)
add_subdirectory(engine/optimize)
add_subdirectory(render)
add_subdirectory(scenarios)
# The MuJoCo peer: skipped (with a configure message) where MuJoCo is not installed.
add_subdirectory(bench/mujoco)
if(FELIS_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(FELIS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FELIS_BUILD_PYTHON)
  include(cmake/felis_python.cmake)
endif()
