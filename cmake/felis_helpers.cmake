# Shared build settings: warnings on everything we compile, optional sanitizers.

set(FELIS_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

if(FELIS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# felis_library(NAME SOURCES ... DEPS ...): a static library of one layer.
function(felis_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${FELIS_WARNINGS})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  # The Python module (python/) links every layer into a shared object.
  if(FELIS_BUILD_PYTHON)
    set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
endfunction()

# felis_test(NAME SOURCES ... DEPS ...): a GoogleTest executable registered with CTest.
# Tests live beside the code they test (foo.cpp -> foo_test.cpp).
function(felis_test name)
  if(NOT FELIS_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${FELIS_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE FELIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()
