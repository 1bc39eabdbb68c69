#include "scenarios/summary_writer.hpp"

#include <cstdio>

namespace felis::scenarios {
namespace {

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

}  // namespace

std::string format_summary(const std::string& scenario_name, const sim::Summary& s,
                           const SummaryExtras& extras) {
  std::string y;
  auto line = [&](const std::string& key, const std::string& value) {
    y += key + ": " + value + "\n";
  };
  line("scenario", scenario_name);
  line("duration", num(s.duration));
  line("mass", num(s.mass));
  line("distance", num(s.distance));
  line("mean_speed", num(s.mean_speed));
  line("steady_speed", num(s.steady_speed));
  line("fell", s.fell ? "true" : "false");
  line("t_stop", num(s.t_stop));
  if (s.fell) line("fall_reason", s.fall_reason);
  line("f_stim", num(s.fitness.f_stim));
  line("f_fall", num(s.fitness.f_fall));
  line("f_dis", num(s.fitness.f_dis));
  line("f_osc", num(s.fitness.f_osc));
  if (s.has_f_phase) line("f_phase", num(s.fitness.f_phase));
  line("F1", num(s.fitness.F1));
  line("F2", num(s.fitness.F2));
  for (const auto& [key, value] : extras.entries) line(key, value);
  line("torso_ax_rms", num(s.torso_ax_rms));
  line("torso_ax_range", "[" + num(s.torso_ax_min) + ", " + num(s.torso_ax_max) + "]");
  line("torso_height_mean", num(s.torso_height_mean));
  line("reference_height", num(s.reference_height));
  const char* legs[4] = {"LF", "RF", "LH", "RH"};
  y += "duty_factor:\n";
  for (int leg = 0; leg < 4; ++leg)
    y += std::string("  ") + legs[leg] + ": " + num(s.gait.duty_factor[leg]) + "\n";
  y += "grf_mean:\n";
  for (int leg = 0; leg < 4; ++leg)
    y += std::string("  ") + legs[leg] + ": " + num(s.grf_mean[leg]) + "\n";
  line("stride_frequency", num(s.gait.stride_frequency));
  line("strides", std::to_string(s.gait.strides));
  y += "phase_offset:\n";
  for (int leg : {0, 1, 3})
    y += std::string("  ") + legs[leg] + ": " + num(s.gait.phase_offset[leg]) + "\n";
  line("steps", std::to_string(s.steps));
  return y;
}

}  // namespace felis::scenarios
