# scenarios: YAML -> typed specs (the only folder that includes yaml-cpp), the runner, the CLI.
add_subdirectory(config)

felis_library(felis_scenarios
  SOURCES model_loader.cpp scenario_loader.cpp controller_factory.cpp summary_writer.cpp
          runner.cpp bench_command.cpp validate_command.cpp muscle_loader.cpp parameter_file.cpp
  DEPS felis_config felis_sim)

add_executable(felis main.cpp)
target_compile_options(felis PRIVATE ${FELIS_WARNINGS})
target_link_libraries(felis PRIVATE felis_scenarios CLI11::CLI11)
set_target_properties(felis PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

felis_test(scenarios_test SOURCES model_loader_test.cpp scenario_loader_test.cpp muscle_loader_test.cpp
           parameter_file_test.cpp
           DEPS felis_scenarios)

