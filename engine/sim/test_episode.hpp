// The episode the sim tests share: the code-built test cat dropped 2 cm onto flat ground.
#pragma once

#include "engine/body/test_model.hpp"
#include "engine/sim/episode.hpp"

namespace felis::sim::testing {

inline EpisodeSpec standing_spec(double duration) {
  EpisodeSpec spec;
  spec.model = body::testing::test_cat();
  spec.world.drop_height = 0.02;
  spec.duration = duration;
  return spec;
}

}  // namespace felis::sim::testing
