# engine/sim: one episode (body + controller + fixed-step loop + recorder + measures).
include(fitness.cmake OPTIONAL)

felis_library(felis_sim
  SOURCES recording.cpp gait_metrics.cpp gait_measures.cpp gait_terms.cpp gait_reading.cpp
          posture_controller.cpp episode.cpp stepped_episode.cpp muscle_driven_controller.cpp
          muscle_stand_controller.cpp reflex_cpg_controller.cpp
  DEPS felis_common felis_body felis_fitness felis_muscle felis_neural felis_reflex)

felis_test(sim_test SOURCES gait_metrics_test.cpp gait_measures_test.cpp gait_terms_test.cpp
           episode_test.cpp stepped_episode_test.cpp
           DEPS felis_sim)
