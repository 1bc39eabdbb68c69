# python/: the `felis` module, a thin pybind11 layer over scenarios/ and engine/ (docs/python.md).
# Output: build/python/felis.<abi>.so and its stub felis.pyi.
pybind11_add_module(felis_python MODULE
  module.cpp conversions.cpp run_bindings.cpp episode_bindings.cpp optimize_bindings.cpp)
set_target_properties(felis_python PROPERTIES OUTPUT_NAME felis
                                              LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_compile_options(felis_python PRIVATE ${FELIS_WARNINGS})
target_link_libraries(felis_python PRIVATE felis_scenarios felis_optimize_command)
add_custom_command(TARGET felis_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/felis.pyi
          ${PROJECT_BINARY_DIR}/python/felis.pyi)

if(FELIS_BUILD_TESTS)
  # tests/python (pytest). A missing pytest fails (exit 1), and so does a run that collects no
  # test (pytest's exit code 5): CTest counts any non-zero exit as a failure.
  add_test(NAME python_tests
           COMMAND ${Python3_EXECUTABLE} -m pytest tests/python -q -p no:cacheprovider
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FELIS_BIN=${PROJECT_BINARY_DIR}/felis"
    PROCESSORS 2 TIMEOUT 600)
endif()
