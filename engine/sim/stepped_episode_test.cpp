#include "engine/sim/stepped_episode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/sim/posture_controller.hpp"
#include "engine/sim/test_episode.hpp"

namespace felis::sim {
namespace {

using testing::standing_spec;

TEST(SteppedEpisode, StepsInPiecesGiveRunEpisodesNumbers) {
  const EpisodeSpec spec = standing_spec(1.0);
  PostureController a(spec.model, PostureGains{}), b(spec.model, PostureGains{});
  const EpisodeResult whole = run_episode(spec, a);
  SteppedEpisode pieces(spec, b);
  EXPECT_EQ(pieces.step(300), 300);
  EXPECT_FALSE(pieces.done());
  EXPECT_EQ(pieces.step(5000), 700);  // only what is left of round(1.0 / 0.001)
  EXPECT_TRUE(pieces.done());
  const EpisodeResult r = pieces.result();
  ASSERT_EQ(r.recording.rows(), whole.recording.rows());
  ASSERT_EQ(r.recording.columns(), whole.recording.columns());
  for (std::size_t row = 0; row < r.recording.rows(); ++row)
    for (int c = 0; c < static_cast<int>(r.recording.columns().size()); ++c)
      ASSERT_EQ(r.recording.at(row, c), whole.recording.at(row, c)) << row << " " << c;
  EXPECT_EQ(r.summary.steps, 1000);
  EXPECT_EQ(r.summary.distance, whole.summary.distance);
  EXPECT_EQ(r.summary.steady_speed, whole.summary.steady_speed);
  EXPECT_EQ(r.summary.fitness.F1, whole.summary.fitness.F1);
}

TEST(SteppedEpisode, PushOnAnUnknownPartThrows) {
  const EpisodeSpec spec = standing_spec(0.1);
  PostureController posture(spec.model, PostureGains{});
  SteppedEpisode episode(spec, posture);
  EXPECT_THROW(episode.push(13, {1.0, 0.0, 0.0}, 0.01), std::invalid_argument);
  EXPECT_THROW(episode.push(-1, {1.0, 0.0, 0.0}, 0.01), std::invalid_argument);
}

}  // namespace
}  // namespace felis::sim
