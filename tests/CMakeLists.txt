# Whole-scenario tests (unit tests live beside the code they test).
felis_test(scenario_run_test SOURCES scenario_run_test.cpp DEPS felis_scenarios)

# The README lists every file of docs/ (and links no missing one).
add_test(NAME docs_index COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_index_test.sh
                                 ${PROJECT_SOURCE_DIR})
