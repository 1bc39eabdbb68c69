# engine/optimize: NSGA-II and CMA-ES (pagmo2) over an abstract problem; a deterministic parallel
# batch evaluator; per-generation outputs, checkpoints and exact resume.
# Only this folder includes pagmo, and only in nsga2_runner.cpp and cmaes_runner.cpp (slow headers).
find_package(pagmo 2.18 REQUIRED)

# MPI (`felis optimize --mpi`, docs/cluster.md) is optional: without it, mpi_unavailable.cpp
# stands in and --mpi says how to get it. Only the mpi_*.cpp files below include mpi.h.
option(FELIS_WITH_MPI "Build `felis optimize --mpi` if MPI is found" ON)
if(FELIS_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  message(STATUS "felis: MPI ${MPI_CXX_VERSION} found: felis optimize --mpi available")
  set(felis_mpi_sources mpi_errors.cpp mpi_protocol.cpp mpi_world.cpp mpi_worker.cpp
                        mpi_batch_evaluator.cpp)
else()
  message(STATUS "felis: MPI not found (or FELIS_WITH_MPI=OFF): felis optimize --mpi unavailable "
                 "(install libopenmpi-dev openmpi-bin: scripts/setup.sh)")
  set(felis_mpi_sources mpi_errors.cpp mpi_unavailable.cpp)
endif()

felis_library(felis_optimize
  SOURCES objective.cpp analytic_objectives.cpp aggregate_objective.cpp parallel_evaluator.cpp
          batch_evaluator.cpp evaluation_journal.cpp pareto_front.cpp output_files.cpp
          search_run.cpp nsga2_runner.cpp cmaes_runner.cpp tear_down_signal.cpp
          ${felis_mpi_sources}
  DEPS felis_common Threads::Threads)
target_link_libraries(felis_optimize PRIVATE Pagmo::pagmo)
# pagmo::cmaes holds Eigen vectors that libpagmo allocates with plain malloc (glibc's is already
# aligned). Under -fsanitize=address Eigen's headers switch to their own aligned allocator
# (Memory.h tests __SANITIZE_ADDRESS__), and freeing libpagmo's memory with it overflows. Say
# what libpagmo was built with, in every build.
set_source_files_properties(cmaes_runner.cpp PROPERTIES COMPILE_DEFINITIONS
                            EIGEN_MALLOC_ALREADY_ALIGNED=1)
if(MPI_CXX_FOUND)
  target_link_libraries(felis_optimize PRIVATE MPI::MPI_CXX)
endif()

felis_test(optimize_test
  SOURCES analytic_objectives_test.cpp aggregate_objective_test.cpp parallel_evaluator_test.cpp
          evaluation_journal_test.cpp pareto_front_test.cpp output_files_test.cpp
          nsga2_runner_test.cpp cmaes_runner_test.cpp tear_down_signal_test.cpp
  DEPS felis_optimize)

# The MPI tests launch mpirun (3 ranks on any machine: --oversubscribe; CI runs as root:
# --allow-run-as-root). mpi_launch.sh sets the environment they need.
if(MPI_CXX_FOUND AND FELIS_BUILD_TESTS)
  add_executable(mpi_batch_evaluator_test mpi_batch_evaluator_test.cpp)
  target_compile_options(mpi_batch_evaluator_test PRIVATE ${FELIS_WARNINGS})
  target_link_libraries(mpi_batch_evaluator_test PRIVATE felis_optimize GTest::gtest)
  set(felis_mpi_launch bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_launch.sh ${MPIEXEC_EXECUTABLE})
  add_test(NAME optimize_mpi_batch_evaluator
           COMMAND ${felis_mpi_launch} 3 $<TARGET_FILE:mpi_batch_evaluator_test>)
  add_test(NAME optimize_mpi_equals_threads
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_equals_threads_test.sh
                   ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:felis> ${CMAKE_CURRENT_BINARY_DIR}/mpi_equals
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME optimize_mpi_killed_worker
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_killed_worker_test.sh
                   ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:felis> ${CMAKE_CURRENT_BINARY_DIR}/mpi_killed
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(optimize_mpi_batch_evaluator optimize_mpi_equals_threads
                       optimize_mpi_killed_worker PROPERTIES PROCESSORS 2 TIMEOUT 400)
endif()
