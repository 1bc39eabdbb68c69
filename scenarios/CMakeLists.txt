# scenarios: YAML -> typed specs (the only folder that includes yaml-cpp), the runner, the CLI.
add_subdirectory(config)

felis_library(felis_scenarios
  SOURCES model_loader.cpp scenario_loader.cpp controller_factory.cpp summary_writer.cpp
          runner.cpp bench_command.cpp bench_parts.cpp muscle_loader.cpp parameter_file.cpp
          parameter_defaults.cpp muscle_bench_scenario.cpp export_command.cpp config_value.cpp
          run_outputs.cpp pareto_record.cpp figures_metrics.cpp figures_command.cpp yaml_text.cpp
  DEPS felis_config felis_sim felis_render felis_optimize)

# `felis optimize` (engine/optimize underneath) and `felis validate`, which knows every file kind.
felis_library(felis_optimize_command
  SOURCES optimize_loader.cpp optimize_terms_loader.cpp optimize_command.cpp episode_objective.cpp
          scenario_instances.cpp machine_description.cpp validate_command.cpp
  DEPS felis_scenarios felis_optimize)

add_executable(felis main.cpp)
target_compile_options(felis PRIVATE ${FELIS_WARNINGS})
target_link_libraries(felis PRIVATE felis_scenarios felis_optimize_command CLI11::CLI11)
set_target_properties(felis PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

felis_test(scenarios_test SOURCES model_loader_test.cpp scenario_loader_test.cpp muscle_loader_test.cpp
           parameter_file_test.cpp parameter_defaults_test.cpp muscle_bench_scenario_test.cpp
           summary_writer_test.cpp export_command_test.cpp config_value_test.cpp
           DEPS felis_scenarios)

felis_test(scenarios_figures_test SOURCES run_outputs_test.cpp figures_command_test.cpp
           DEPS felis_scenarios)

felis_test(optimize_command_test SOURCES optimize_loader_test.cpp optimize_command_test.cpp
           DEPS felis_optimize_command)

# Every file in configs/ (and the optimiser's committed answers) through `felis validate`.
# Each optimise file loads its scenarios at both ends of every free key, and each load times the
# RG network (about 3 s an optimise file in Release): 43 s in Release, 214-230 s under ASan +
# UBSan with a search running on the same 2 cores (2026-12-20), hence the long timeout.
add_test(NAME validate_configs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate_configs_test.sh $<TARGET_FILE:felis>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(validate_configs PROPERTIES TIMEOUT 900)

# Issue 15: a `felis run` killed with SIGTERM or SIGINT leaves no temporary file.
add_test(NAME run_killed_leaves_no_temporary
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_killed_test.sh $<TARGET_FILE:felis>
                 ${CMAKE_CURRENT_BINARY_DIR}/run_killed
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(run_killed_leaves_no_temporary PROPERTIES TIMEOUT 120)

# Issue 14's done-when on the committed gait search: threads 1 = threads 2 = kill -9 + --resume.
add_test(NAME optimize_gait_threads_and_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/optimize_gait_resume_test.sh $<TARGET_FILE:felis>
                 ${CMAKE_CURRENT_BINARY_DIR}/optimize_gait_resume
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(optimize_gait_threads_and_resume PROPERTIES PROCESSORS 2 TIMEOUT 300)
