// One episode: the body, a controller, the fixed-step loop, the recorder and the summary measures.
#pragma once

#include <array>
#include <functional>
#include <string>

#include "engine/body/cat_body.hpp"
#include "engine/sim/controller.hpp"
#include "engine/sim/fitness.hpp"
#include "engine/sim/gait_metrics.hpp"
#include "engine/sim/recording.hpp"

namespace felis::sim {

// The episode's own stance detector: a measurement, not a control decision. It is used only for a
// controller that makes no stance decision of its own (Controller::stance_flags() == nullptr: the
// stand and posture controllers). A ReflexCpgController switches its muscles between the stance
// and swing laws with its own detector (ControllerParams::stance_F_on / stance_F_off, 0.05 / 0.02
// body weight by default, tuned with the gaits); the episode then records and measures that one,
// so `<leg>_stance` is the state the laws saw. The thresholds here are lower because nothing
// acts on them: any load is contact.
struct StanceThresholds {
  // A foot enters stance when its normal force rises above `on` and leaves it when the force falls
  // below `off` (hysteresis), both as fractions of the animal's weight m g.
  double on = 0.02;
  double off = 0.01;
};

struct EpisodeSpec {
  body::ModelSpec model;
  body::WorldSpec world;
  double duration = 5.0;      // s
  int record_every = 5;       // physics steps between recorded samples (5 ms at dt = 1 ms)
  bool stop_on_fall = false;  // end the episode at the first fall (the optimiser does)
  double measure_from = 1.0;  // s; gait and acceleration measures ignore the start-up before this
  double min_swing = 0.06;    // s; shorter unloadings are not steps in the gait measures
  StanceThresholds stance;
  FitnessOptions fitness;         // how eqs 28-33 are read (docs/model.md)
  double desired_distance = 3.0;  // m, d_l of eq 32 (for a 5 s episode, see FitnessOptions)
  // Footfall phases after LH that the CPG pattern asks for (legs LF RF LH RH); the target of
  // fitness.phase_gain. has_target_phase is false for controllers without a CPG.
  std::array<double, 4> target_phase{};
  bool has_target_phase = false;
};

struct Summary {
  double duration = 0.0;      // s, as asked
  double mass = 0.0;          // kg, whole animal
  double distance = 0.0;      // m, torso x travelled until t_stop
  double mean_speed = 0.0;    // m/s, distance / t_stop
  double steady_speed = 0.0;  // m/s, mean torso x velocity over [measure_from, t_stop]
  bool fell = false;
  double t_stop = 0.0;        // s, time of the fall, else the duration
  std::string fall_reason;    // "", "torso low", "tilt", "body contact"
  double torso_ax_rms = 0.0;  // m/s^2, over [measure_from, t_stop]
  double torso_ax_min = 0.0, torso_ax_max = 0.0;
  double torso_height_mean = 0.0;               // m, over [measure_from, t_stop]
  std::array<double, 4> grf_mean{};             // N per foot over [measure_from, t_stop]
  std::array<double, 4> stance_fraction_end{};  // stance of each leg in the final sample
  FitnessTerms fitness;                         // eqs 28-33, accumulated at every recorded sample
  double reference_height = 0.0;
  GaitMetrics gait;
  bool has_f_phase = false;  // fitness.f_phase was measured (the episode has a CPG pattern)
  long steps = 0;
  // Gait measures for the optimiser's objective (engine/sim/gait_measures.hpp), all over
  // [measure_from, t_stop]; legs LF RF LH RH. Defined in docs/configuration.md ("Outputs").
  double survived_fraction = 0.0;          // t_stop / duration (1 if it did not fall)
  double cycle = 0.0;                      // s, 1 / gait.stride_frequency (0 without a stride)
  double stride_length = 0.0;              // m, steady_speed x cycle (0 without a stride)
  std::array<double, 4> swing_duration{};  // s, mean swing of at least min_swing (0 if none)
  std::array<double, 4> foot_clearance{};  // m, mean (highest toe - toe at touch-down) per swing
  std::array<int, 4> short_liftoffs{};     // lift-offs whose swing was shorter than min_swing
  double phase_error_max = 0.0;  // cycles, worst footfall phase error (0.5 no stride, 0 no target)
  double cost_of_transport = 0.0;        // sum S^2 dt / (m g max(distance, 0.01 m)), docs/model.md
  double speed_fluctuation = 0.0;        // m/s, rms of (torso vx - steady_speed)
  double pitch_fluctuation = 0.0;        // rad, rms of the torso pitch about its mean
  double forward_window_fraction = 0.0;  // fraction of 50 ms windows with mean torso vx > 0
};

struct EpisodeResult {
  Recording recording;
  Summary summary;
};

// Called after every physics step (for rendering); may be empty.
using StepObserver = std::function<void(const body::CatBody&)>;

EpisodeResult run_episode(const EpisodeSpec& spec, Controller& controller,
                          const StepObserver& observer = {});

// The fall rule: torso below half its standing height, |roll| or |pitch| above 45 degrees, or any
// body part other than a foot on the ground. Returns the reason, or "" when standing.
std::string fall_reason(const body::Sensors& s, double reference_height,
                        const std::array<double, 3>& ground_normal);

}  // namespace felis::sim
