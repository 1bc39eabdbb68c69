# engine/reflex: the paper's muscle-reflex laws (eqs 8-27), stance/swing detection, and the
# controller parameter set by name. Plain numbers only: no YAML, no Bullet.
felis_library(felis_reflex
  SOURCES
    muscle_layout.cpp
    controller_params.cpp
    sensor_signals.cpp
    stance_detector.cpp
    swing_gate.cpp
    rg_phase_clock.cpp
    delay_line.cpp
    low_pass.cpp
    hindlimb_reflex.cpp
    forelimb_reflex.cpp
    reflex_controller.cpp
)

felis_test(felis_reflex_test
  SOURCES
    muscle_layout_test.cpp
    controller_params_test.cpp
    sensor_signals_test.cpp
    stance_detector_test.cpp
    swing_gate_test.cpp
    rg_phase_clock_test.cpp
    delay_line_test.cpp
    low_pass_test.cpp
    hindlimb_reflex_test.cpp
    forelimb_reflex_test.cpp
    reflex_controller_test.cpp
    support_feedback_test.cpp
  DEPS felis_reflex
)
