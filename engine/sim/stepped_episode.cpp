#include "engine/sim/stepped_episode.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/sim/gait_measures.hpp"
#include "engine/sim/timeseries_columns.hpp"

namespace felis::sim {
namespace {

std::vector<std::string> all_columns(Controller& controller) {
  std::vector<std::string> columns = columns::body_columns();
  const std::vector<std::string> extra = controller.channel_names();
  columns.insert(columns.end(), extra.begin(), extra.end());
  return columns;
}

}  // namespace

SteppedEpisode::SteppedEpisode(const EpisodeSpec& spec, Controller& controller,
                               StepObserver observer)
    : spec_(spec),
      controller_(controller),
      observer_(std::move(observer)),
      cat_(spec.model, spec.world),
      dt_(spec.world.timestep),
      normal_{-std::sin(spec.world.slope), 0.0, std::cos(spec.world.slope)},
      planned_steps_(std::lround(spec.duration / spec.world.timestep)),
      record_every_(std::max(1, spec.record_every)),
      result_{Recording(all_columns(controller)), {}},
      fitness_(spec.fitness) {
  Summary& sum = result_.summary;
  sum.duration = spec.duration;
  sum.mass = cat_.total_mass();
  sum.reference_height = cat_.reference_torso_height();
  sum.t_stop = spec.duration;
  // Stance from each foot's own load with hysteresis (the reflex layer's detector), unless the
  // controller decides stance itself.
  const double weight = cat_.total_mass() * spec.world.gravity;
  for (int leg = 0; leg < 4; ++leg) {
    detectors_.emplace_back(spec.stance.on * weight, spec.stance.off * weight);
    stance_[leg] = cat_.sensors().foot_force[leg] > 0.0;
    detectors_[leg].reset(stance_[leg]);
  }
  row_.resize(result_.recording.columns().size());
  controller_.reset(cat_.sensors());
  x0_ = cat_.sensors().torso_position[0];
  velocity_at_last_record_ = cat_.sensors().torso_velocity;
  record(cat_.sensors());
}

void SteppedEpisode::record(const body::Sensors& s) {
  Summary& sum = result_.summary;
  // Torso acceleration as the mean over the recording interval (a 1 ms finite difference is
  // dominated by contact impulses).
  const double interval = record_every_ * dt_;
  const double ax = (s.torso_velocity[0] - velocity_at_last_record_[0]) / interval;
  const double az = (s.torso_velocity[2] - velocity_at_last_record_[2]) / interval;
  velocity_at_last_record_ = s.torso_velocity;
  std::size_t i = 0;
  auto put = [&](double v) { row_[i++] = v; };
  put(s.time);
  for (double v : s.torso_position) put(v);
  for (double v : s.torso_velocity) put(v);
  put(ax);
  put(az);
  put(s.torso_pitch);
  put(s.torso_roll);
  put(s.torso_yaw);
  for (int leg = 0; leg < 4; ++leg) {
    put(s.foot_force[leg]);
    put(stance_[leg] ? 1.0 : 0.0);
  }
  for (int j = 0; j < body::kNumJoints; ++j) {
    put(s.joint_angle[j]);
    put(s.joint_velocity[j]);
    put(torques_[j]);
    put(cat_.passive_torques()[j]);
  }
  for (int leg = 0; leg < 4; ++leg) {
    put(s.foot_position[leg][0]);
    put(s.foot_position[leg][2]);
  }
  controller_.channel_values(channels_);
  for (double v : channels_) put(v);
  result_.recording.append(row_);
  if (!sum.fell) {
    controller_.stimulations(stimulations_);
    fitness_.add_sample(stimulations_.data(), stimulations_.size(), ax, interval);
  }
  if (s.time >= spec_.measure_from - 1e-12 && !sum.fell) {
    if (measured_ == 0) sum.torso_ax_min = sum.torso_ax_max = ax;
    ax_sq_ += ax * ax;
    sum.torso_ax_min = std::min(sum.torso_ax_min, ax);
    sum.torso_ax_max = std::max(sum.torso_ax_max, ax);
    height_sum_ += s.torso_position[2];
    vx_sum_ += s.torso_velocity[0];
    for (int leg = 0; leg < 4; ++leg) grf_sum_[leg] += s.foot_force[leg];
    ++measured_;
    window_time_.push_back(s.time);
    window_x_.push_back(s.torso_position[0]);
    window_vx_.push_back(s.torso_velocity[0]);
    window_pitch_.push_back(s.torso_pitch);
    double effort = 0.0;
    for (double S : stimulations_) effort += S * S;
    window_effort_.push_back(effort);
    for (int leg = 0; leg < 4; ++leg) {
      window_stance_[leg].push_back(stance_[leg] ? 1.0 : 0.0);
      const auto& p = s.foot_position[leg];
      window_toe_[leg].push_back(p[0] * normal_[0] + p[1] * normal_[1] + p[2] * normal_[2]);
    }
  }
}

bool SteppedEpisode::done() const {
  return step_ >= planned_steps_ || (result_.summary.fell && spec_.stop_on_fall);
}

void SteppedEpisode::push(int part, const body::Vec3& force, double duration) {
  if (part < 0 || part > body::kNumJoints)
    throw std::invalid_argument("push: body part " + std::to_string(part) + " is not 0.." +
                                std::to_string(body::kNumJoints));
  push_part_ = part;
  push_force_ = force;
  push_steps_left_ = std::max(1L, std::lround(duration / dt_));
}

long SteppedEpisode::step(long n) {
  long taken = 0;
  for (; taken < n && !done(); ++taken) step();
  return taken;
}

void SteppedEpisode::step() {
  if (done()) return;
  Summary& sum = result_.summary;
  controller_.update(cat_.sensors(), dt_, torques_);
  cat_.set_joint_torques(torques_);
  if (push_steps_left_ > 0) {
    cat_.add_external_force(push_part_, push_force_);
    --push_steps_left_;
  }
  cat_.step();
  ++step_;
  const body::Sensors& s = cat_.sensors();
  if (const std::array<bool, 4>* own = controller_.stance_flags()) {
    stance_ = *own;
  } else {
    for (int leg = 0; leg < 4; ++leg) stance_[leg] = detectors_[leg].update(s.foot_force[leg]);
  }
  if (observer_) observer_(cat_);
  if (!sum.fell) {
    const std::string reason = fall_reason(s, sum.reference_height, normal_);
    if (!reason.empty()) {
      sum.fell = true;
      sum.fall_reason = reason;
      sum.t_stop = s.time;
      sum.distance = s.torso_position[0] - x0_;
    }
  }
  if (step_ % record_every_ == 0) record(s);
}

EpisodeResult SteppedEpisode::result() const {
  EpisodeResult result = result_;
  Summary& sum = result.summary;
  sum.steps = step_;
  const body::Sensors& s = cat_.sensors();
  if (!sum.fell) sum.distance = s.torso_position[0] - x0_;
  sum.mean_speed = sum.t_stop > 0 ? sum.distance / sum.t_stop : 0.0;
  if (measured_ > 0) {
    sum.torso_ax_rms = std::sqrt(ax_sq_ / measured_);
    sum.torso_height_mean = height_sum_ / measured_;
    sum.steady_speed = vx_sum_ / measured_;
    for (int leg = 0; leg < 4; ++leg) sum.grf_mean[leg] = grf_sum_[leg] / measured_;
  }
  for (int leg = 0; leg < 4; ++leg) sum.stance_fraction_end[leg] = stance_[leg] ? 1.0 : 0.0;
  sum.fitness = fitness_.terms(spec_.duration, sum.t_stop, sum.distance, spec_.desired_distance);

  const Recording& rec = result.recording;
  std::array<std::vector<double>, 4> stance_series;
  for (int leg = 0; leg < 4; ++leg)
    stance_series[leg] = rec.series(columns::leg_column(leg, "stance"));
  std::vector<double> time = rec.series("t");
  // Gait measures only over the time the cat was up.
  while (!time.empty() && time.back() > sum.t_stop) {
    time.pop_back();
    for (auto& st : stance_series) st.pop_back();
  }
  sum.gait = gait_metrics(time, stance_series, spec_.measure_from, spec_.min_swing);
  if (spec_.has_target_phase) {
    sum.has_f_phase = true;
    sum.fitness.f_phase = footfall_phase_error(sum.gait, spec_.target_phase);
    sum.fitness.F1 += spec_.fitness.phase_gain * sum.fitness.f_phase;
    sum.phase_error_max = phase_error_max(sum.gait, spec_.target_phase);
  }

  sum.survived_fraction = spec_.duration > 0 ? sum.t_stop / spec_.duration : 0.0;
  if (sum.gait.stride_frequency > 0) {
    sum.cycle = 1.0 / sum.gait.stride_frequency;
    sum.stride_length = sum.steady_speed * sum.cycle;
  }
  const SwingMeasures swings =
      swing_measures(window_time_, window_stance_, window_toe_, spec_.min_swing);
  sum.swing_duration = swings.swing_duration;
  sum.foot_clearance = swings.foot_clearance;
  sum.short_liftoffs = swings.short_liftoffs;
  sum.cost_of_transport = cost_of_transport(window_effort_, record_every_ * dt_, window_x_,
                                            sum.mass, spec_.world.gravity);
  sum.speed_fluctuation = speed_fluctuation(window_vx_, sum.steady_speed);
  sum.pitch_fluctuation = pitch_fluctuation(window_pitch_);
  sum.forward_window_fraction = forward_window_fraction(window_time_, window_vx_, 0.05);
  return result;
}

}  // namespace felis::sim
