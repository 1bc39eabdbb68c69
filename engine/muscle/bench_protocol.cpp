#include "engine/muscle/bench_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace felis::muscle {

namespace {

double protocol_length(const BenchProtocol& protocol, double t) {
  if (protocol.type == BenchProtocol::isokinetic) {
    return protocol.l_mtu_start + protocol.velocity * t;
  }
  return protocol.l_mtu;
}

BenchSample sample_of(double t, double l_mtu, const MuscleState& s) {
  return BenchSample{t, s.stim, s.act, l_mtu, s.l_ce, s.v_ce, s.force};
}

}  // namespace

std::vector<BenchSample> run_muscle_bench(const MuscleParams& p, const BenchProtocol& protocol,
                                          double duration, double dt, int record_every) {
  std::vector<BenchSample> samples;
  if (!(dt > 0.0) || !(duration >= 0.0)) return samples;
  record_every = std::max(1, record_every);
  const long steps = std::lround(duration / dt);
  samples.reserve(static_cast<size_t>(steps / record_every + 2));

  MuscleState s = equilibrium_state(p, protocol_length(protocol, 0.0), protocol.initial_activation);
  s.stim = clip_stimulation(protocol.stimulation, p);
  samples.push_back(sample_of(0.0, protocol_length(protocol, 0.0), s));
  for (long k = 0; k < steps; ++k) {
    const double t = k * dt;
    step_mtu(p, dt, protocol.stimulation, protocol_length(protocol, t), s);
    if ((k + 1) % record_every == 0) {
      // l_MTU reported at the end of the step (the length the next step starts from).
      samples.push_back(sample_of((k + 1) * dt, protocol_length(protocol, (k + 1) * dt), s));
    } else if (k + 1 == steps) {
      samples.push_back(sample_of((k + 1) * dt, protocol_length(protocol, (k + 1) * dt), s));
    }
  }
  return samples;
}

std::vector<ForceLengthPoint> force_length_sweep(const MuscleParams& p, double l_mtu_min,
                                                 double l_mtu_max, int n, double stimulation,
                                                 double settle_time, double dt) {
  std::vector<ForceLengthPoint> points;
  for (int i = 0; i < n; ++i) {
    const double l_mtu = n > 1 ? l_mtu_min + (l_mtu_max - l_mtu_min) * i / (n - 1) : l_mtu_min;
    BenchProtocol protocol;
    protocol.type = BenchProtocol::isometric;
    protocol.l_mtu = l_mtu;
    protocol.stimulation = stimulation;
    const std::vector<BenchSample> run =
        run_muscle_bench(p, protocol, settle_time, dt, std::numeric_limits<int>::max());
    const BenchSample& last = run.back();
    points.push_back({l_mtu, last.l_ce / p.l_opt, last.force / p.f_max});
  }
  return points;
}

std::vector<ForceVelocityPoint> force_velocity_sweep(const MuscleParams& p, double v_min,
                                                     double v_max, int n, double stimulation,
                                                     double lead, double dt) {
  std::vector<ForceVelocityPoint> points;
  const double act = clip_stimulation(stimulation, p);
  for (int i = 0; i < n; ++i) {
    const double u = n > 1 ? v_min + (v_max - v_min) * i / (n - 1) : v_min;
    if (u == 0.0) {
      // No motion: the isometric point at l_CE = l_opt (f = A by the force balance).
      const double eps = p.curves.tendon_reference_strain * std::sqrt(act);
      const MuscleState s = equilibrium_state(p, p.l_opt + p.l_slack * (1.0 + eps), act);
      points.push_back({0.0, 0.0, s.force / p.f_max});
      continue;
    }
    // Start on the side of l_opt the ramp moves away from, at static equilibrium.
    const double x_start = u < 0.0 ? 1.0 + lead : 1.0 - lead;
    const double f_start =
        act * force_length(x_start, p.curves) + parallel_force(x_start, p.curves);
    const double eps_start = p.curves.tendon_reference_strain * std::sqrt(f_start);
    const double l_mtu_start = x_start * p.l_opt + p.l_slack * (1.0 + eps_start);
    MuscleState s = equilibrium_state(p, l_mtu_start, act);
    const double t_end = std::min(20.0, 3.0 * lead * p.l_opt / std::fabs(u) + 0.5);
    double x_prev = s.l_ce / p.l_opt;
    double f_prev = s.force;
    double v_prev = s.v_ce;
    for (long k = 0; k * dt < t_end; ++k) {
      step_mtu(p, dt, act, l_mtu_start + u * k * dt, s);
      const double x = s.l_ce / p.l_opt;
      if ((x_prev - 1.0) * (x - 1.0) <= 0.0 && x != x_prev) {
        const double w = (1.0 - x_prev) / (x - x_prev);  // linear interpolation to l_CE = l_opt
        const double v_ce = v_prev + w * (s.v_ce - v_prev);
        const double force = f_prev + w * (s.force - f_prev);
        points.push_back({u, v_ce / (p.v_max * p.l_opt), force / p.f_max});
        break;
      }
      x_prev = x;
      f_prev = s.force;
      v_prev = s.v_ce;
    }
  }
  return points;
}

}  // namespace felis::muscle
