# Whole-scenario tests (unit tests live beside the code they test).
felis_test(scenario_run_test SOURCES scenario_run_test.cpp DEPS felis_scenarios)
