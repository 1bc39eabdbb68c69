# engine/neural: rhythm generator (coupled Matsuoka oscillators) and pattern formation (paper eqs
# 1-7). Plain C++17, no YAML/Bullet/GL.
felis_library(felis_neural
  SOURCES
    matsuoka.cpp
    rhythm_generator.cpp
    gait_presets.cpp
    phase_shaping.cpp
    phase_analysis.cpp
    pf_bump.cpp
    pf_neuron_pool.cpp
    pattern_formation.cpp)

felis_test(neural_matsuoka_test SOURCES matsuoka_test.cpp DEPS felis_neural)
felis_test(neural_rhythm_generator_test SOURCES rhythm_generator_test.cpp DEPS felis_neural)
felis_test(neural_gait_presets_test SOURCES gait_presets_test.cpp DEPS felis_neural)
felis_test(neural_phase_shaping_test SOURCES phase_shaping_test.cpp DEPS felis_neural)
felis_test(neural_phase_analysis_test SOURCES phase_analysis_test.cpp DEPS felis_neural)
felis_test(neural_pf_bump_test SOURCES pf_bump_test.cpp DEPS felis_neural)
felis_test(neural_pf_neuron_pool_test SOURCES pf_neuron_pool_test.cpp DEPS felis_neural)
felis_test(neural_pattern_formation_test SOURCES pattern_formation_test.cpp DEPS felis_neural)
