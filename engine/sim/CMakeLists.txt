# engine/sim: one episode (body + controller + fixed-step loop + recorder + measures).
include(fitness.cmake OPTIONAL)

felis_library(felis_sim SOURCES recording.cpp gait_metrics.cpp posture_controller.cpp episode.cpp
              DEPS felis_body felis_fitness)

felis_test(sim_test SOURCES gait_metrics_test.cpp episode_test.cpp DEPS felis_sim)
