// One episode advanced a step at a time: what run_episode loops over, and what a caller that
// needs to look at (or push) the body between steps uses directly (the Python module's Episode).
// Stepping in pieces gives bit-identical numbers to one run_episode: both run this class.
#pragma once

#include <array>
#include <vector>

#include "engine/reflex/stance_detector.hpp"
#include "engine/sim/episode.hpp"

namespace felis::sim {

class SteppedEpisode {
 public:
  // Builds the body, resets the controller and records the first sample. `controller` and the
  // observer must outlive this object.
  SteppedEpisode(const EpisodeSpec& spec, Controller& controller, StepObserver observer = {});
  SteppedEpisode(const SteppedEpisode&) = delete;
  SteppedEpisode& operator=(const SteppedEpisode&) = delete;

  // One physics step (controller, body, stance, fall check, recording). Does nothing once done().
  void step();
  // Up to n steps (fewer when the episode ends); returns the steps taken.
  long step(long n);
  // True after round(duration / timestep) steps, or at the first fall when spec.stop_on_fall.
  bool done() const;

  // An external force (N, world frame) on one body part's centre of mass for the next
  // round(duration / timestep) steps (at least one), replacing any push still running.
  // Throws std::invalid_argument for a part outside 0..12.
  // part: 0 torso, 1 + 3 * leg + k for segment k of leg LF RF LH RH.
  void push(int part, const body::Vec3& force, double duration);

  double time() const { return cat_.sensors().time; }
  long steps_taken() const { return step_; }
  const body::CatBody& body() const { return cat_; }
  const Recording& recording() const { return result_.recording; }
  // The actuator torques (N m) the controller asked for in the last step.
  const JointTorques& joint_torques() const { return torques_; }
  // Whether each leg is in stance (the controller's own flags or the load detectors).
  const std::array<bool, 4>& stance() const { return stance_; }

  // The recording and the summary measures of the steps taken so far (the episode may go on).
  EpisodeResult result() const;

 private:
  void record(const body::Sensors& s);

  EpisodeSpec spec_;
  Controller& controller_;
  StepObserver observer_;
  body::CatBody cat_;
  double dt_;
  std::array<double, 3> normal_;
  long planned_steps_;
  int record_every_;
  EpisodeResult result_;
  std::vector<reflex::StanceDetector> detectors_;
  std::array<bool, 4> stance_{};
  JointTorques torques_{};
  std::vector<double> row_, channels_, stimulations_;
  FitnessAccumulator fitness_;
  double x0_;
  body::Vec3 velocity_at_last_record_;
  double ax_sq_ = 0.0, height_sum_ = 0.0, vx_sum_ = 0.0;
  std::array<double, 4> grf_sum_{};
  long measured_ = 0;
  // The measured window's samples, for the gait measures (gait_measures.hpp).
  std::vector<double> window_time_, window_x_, window_vx_, window_pitch_, window_effort_;
  std::array<std::vector<double>, 4> window_stance_, window_toe_;
  long step_ = 0;
  int push_part_ = 0;
  body::Vec3 push_force_{};
  long push_steps_left_ = 0;
};

}  // namespace felis::sim
