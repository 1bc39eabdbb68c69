#include "engine/sim/episode.hpp"

#include <cmath>

#include "engine/reflex/stance_detector.hpp"
#include "engine/sim/gait_measures.hpp"

namespace felis::sim {
namespace {

std::vector<std::string> base_columns() {
  std::vector<std::string> c{"t",        "torso_x",     "torso_y",    "torso_z",
                             "torso_vx", "torso_vy",    "torso_vz",   "torso_ax",
                             "torso_az", "torso_pitch", "torso_roll", "torso_yaw"};
  for (int leg = 0; leg < body::kNumLegs; ++leg) {
    const std::string l = body::kLegNames[leg];
    c.push_back(l + "_grf");
    c.push_back(l + "_stance");
  }
  for (int leg = 0; leg < body::kNumLegs; ++leg)
    for (int k = 0; k < body::kJointsPerLeg; ++k) {
      const std::string j = std::string(body::kLegNames[leg]) + "_" + body::joint_name(leg, k);
      c.push_back(j + "_angle");
      c.push_back(j + "_velocity");
      c.push_back(j + "_torque");
      c.push_back(j + "_passive_torque");
    }
  for (int leg = 0; leg < body::kNumLegs; ++leg) {
    const std::string l = body::kLegNames[leg];
    c.push_back(l + "_foot_x");
    c.push_back(l + "_foot_z");
  }
  return c;
}

}  // namespace

std::string fall_reason(const body::Sensors& s, double reference_height,
                        const std::array<double, 3>& n) {
  const auto& p = s.torso_position;
  const double height = p[0] * n[0] + p[1] * n[1] + p[2] * n[2];
  if (height < 0.5 * reference_height) return "torso low";
  const double limit = M_PI / 4;
  if (std::abs(s.torso_roll) > limit || std::abs(s.torso_pitch) > limit) return "tilt";
  if (s.non_foot_contact) return "body contact";
  return "";
}

EpisodeResult run_episode(const EpisodeSpec& spec, Controller& controller,
                          const StepObserver& observer) {
  body::CatBody cat(spec.model, spec.world);
  const double dt = spec.world.timestep;
  const double weight = cat.total_mass() * spec.world.gravity;
  const std::array<double, 3> normal{-std::sin(spec.world.slope), 0.0, std::cos(spec.world.slope)};

  std::vector<std::string> columns = base_columns();
  const std::vector<std::string> extra = controller.channel_names();
  columns.insert(columns.end(), extra.begin(), extra.end());
  EpisodeResult result{Recording(columns), {}};
  Summary& sum = result.summary;
  sum.duration = spec.duration;
  sum.mass = cat.total_mass();
  sum.reference_height = cat.reference_torso_height();

  const long steps = std::lround(spec.duration / dt);
  const int record_every = std::max(1, spec.record_every);
  // Stance from each foot's own load with hysteresis (the reflex layer's detector), unless the
  // controller decides stance itself.
  std::array<reflex::StanceDetector, 4> detectors{
      reflex::StanceDetector(spec.stance.on * weight, spec.stance.off * weight),
      reflex::StanceDetector(spec.stance.on * weight, spec.stance.off * weight),
      reflex::StanceDetector(spec.stance.on * weight, spec.stance.off * weight),
      reflex::StanceDetector(spec.stance.on * weight, spec.stance.off * weight)};
  std::array<bool, 4> stance{};
  for (int leg = 0; leg < 4; ++leg) {
    stance[leg] = cat.sensors().foot_force[leg] > 0.0;
    detectors[leg].reset(stance[leg]);
  }
  JointTorques torques{};
  std::vector<double> row(columns.size()), channels, stimulations;
  FitnessAccumulator fitness(spec.fitness);
  controller.reset(cat.sensors());
  const double x0 = cat.sensors().torso_position[0];
  body::Vec3 velocity_at_last_record = cat.sensors().torso_velocity;
  double ax_sq = 0.0, height_sum = 0.0, vx_sum = 0.0;
  std::array<double, 4> grf_sum{};
  long measured = 0;
  // The measured window's samples, for the gait measures (gait_measures.hpp).
  std::vector<double> window_time, window_x, window_vx, window_effort;
  std::array<std::vector<double>, 4> window_stance, window_toe;
  sum.t_stop = spec.duration;

  auto record = [&](const body::Sensors& s) {
    // Torso acceleration as the mean over the recording interval (a 1 ms finite difference is
    // dominated by contact impulses).
    const double interval = record_every * dt;
    const double ax = (s.torso_velocity[0] - velocity_at_last_record[0]) / interval;
    const double az = (s.torso_velocity[2] - velocity_at_last_record[2]) / interval;
    velocity_at_last_record = s.torso_velocity;
    std::size_t i = 0;
    auto put = [&](double v) { row[i++] = v; };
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
      put(stance[leg] ? 1.0 : 0.0);
    }
    for (int j = 0; j < body::kNumJoints; ++j) {
      put(s.joint_angle[j]);
      put(s.joint_velocity[j]);
      put(torques[j]);
      put(cat.passive_torques()[j]);
    }
    for (int leg = 0; leg < 4; ++leg) {
      put(s.foot_position[leg][0]);
      put(s.foot_position[leg][2]);
    }
    controller.channel_values(channels);
    for (double v : channels) put(v);
    result.recording.append(row);
    if (!sum.fell) {
      controller.stimulations(stimulations);
      fitness.add_sample(stimulations.data(), stimulations.size(), ax, interval);
    }
    if (s.time >= spec.measure_from - 1e-12 && !sum.fell) {
      if (measured == 0) sum.torso_ax_min = sum.torso_ax_max = ax;
      ax_sq += ax * ax;
      sum.torso_ax_min = std::min(sum.torso_ax_min, ax);
      sum.torso_ax_max = std::max(sum.torso_ax_max, ax);
      height_sum += s.torso_position[2];
      vx_sum += s.torso_velocity[0];
      for (int leg = 0; leg < 4; ++leg) grf_sum[leg] += s.foot_force[leg];
      ++measured;
      window_time.push_back(s.time);
      window_x.push_back(s.torso_position[0]);
      window_vx.push_back(s.torso_velocity[0]);
      double effort = 0.0;
      for (double S : stimulations) effort += S * S;
      window_effort.push_back(effort);
      for (int leg = 0; leg < 4; ++leg) {
        window_stance[leg].push_back(stance[leg] ? 1.0 : 0.0);
        const auto& p = s.foot_position[leg];
        window_toe[leg].push_back(p[0] * normal[0] + p[1] * normal[1] + p[2] * normal[2]);
      }
    }
  };

  record(cat.sensors());
  long step = 0;
  for (; step < steps; ++step) {
    controller.update(cat.sensors(), dt, torques);
    cat.set_joint_torques(torques);
    cat.step();
    const body::Sensors& s = cat.sensors();
    if (const std::array<bool, 4>* own = controller.stance_flags()) {
      stance = *own;
    } else {
      for (int leg = 0; leg < 4; ++leg) stance[leg] = detectors[leg].update(s.foot_force[leg]);
    }
    if (observer) observer(cat);
    if (!sum.fell) {
      const std::string reason = fall_reason(s, sum.reference_height, normal);
      if (!reason.empty()) {
        sum.fell = true;
        sum.fall_reason = reason;
        sum.t_stop = s.time;
        sum.distance = s.torso_position[0] - x0;
      }
    }
    if ((step + 1) % record_every == 0) record(s);
    if (sum.fell && spec.stop_on_fall) {
      ++step;
      break;
    }
  }
  sum.steps = step;
  const body::Sensors& s = cat.sensors();
  if (!sum.fell) sum.distance = s.torso_position[0] - x0;
  sum.mean_speed = sum.t_stop > 0 ? sum.distance / sum.t_stop : 0.0;
  if (measured > 0) {
    sum.torso_ax_rms = std::sqrt(ax_sq / measured);
    sum.torso_height_mean = height_sum / measured;
    sum.steady_speed = vx_sum / measured;
    for (int leg = 0; leg < 4; ++leg) sum.grf_mean[leg] = grf_sum[leg] / measured;
  }
  for (int leg = 0; leg < 4; ++leg) sum.stance_fraction_end[leg] = stance[leg] ? 1.0 : 0.0;
  sum.fitness = fitness.terms(spec.duration, sum.t_stop, sum.distance, spec.desired_distance);

  const Recording& rec = result.recording;
  std::array<std::vector<double>, 4> stance_series;
  for (int leg = 0; leg < 4; ++leg)
    stance_series[leg] = rec.series(std::string(body::kLegNames[leg]) + "_stance");
  std::vector<double> time = rec.series("t");
  // Gait measures only over the time the cat was up.
  while (!time.empty() && time.back() > sum.t_stop) {
    time.pop_back();
    for (auto& st : stance_series) st.pop_back();
  }
  sum.gait = gait_metrics(time, stance_series, spec.measure_from, spec.min_swing);
  if (spec.has_target_phase) {
    sum.has_f_phase = true;
    sum.fitness.f_phase = footfall_phase_error(sum.gait, spec.target_phase);
    sum.fitness.F1 += spec.fitness.phase_gain * sum.fitness.f_phase;
    sum.phase_error_max = phase_error_max(sum.gait, spec.target_phase);
  }

  sum.survived_fraction = spec.duration > 0 ? sum.t_stop / spec.duration : 0.0;
  if (sum.gait.stride_frequency > 0) {
    sum.cycle = 1.0 / sum.gait.stride_frequency;
    sum.stride_length = sum.steady_speed * sum.cycle;
  }
  const SwingMeasures swings =
      swing_measures(window_time, window_stance, window_toe, spec.min_swing);
  sum.swing_duration = swings.swing_duration;
  sum.foot_clearance = swings.foot_clearance;
  sum.short_liftoffs = swings.short_liftoffs;
  sum.cost_of_transport =
      cost_of_transport(window_effort, record_every * dt, window_x, sum.mass, spec.world.gravity);
  sum.speed_fluctuation = speed_fluctuation(window_vx, sum.steady_speed);
  sum.forward_window_fraction = forward_window_fraction(window_time, window_vx, 0.05);
  return result;
}

}  // namespace felis::sim
