#include "scenarios/summary_writer.hpp"

#include <yaml-cpp/yaml.h>

#include "engine/common/legs.hpp"
#include "engine/common/number_text.hpp"
#include "scenarios/yaml_text.hpp"

namespace felis::scenarios {
namespace {

std::string num(double v) { return yaml_number_text(v); }

template <typename T, typename Format>
void per_leg(YAML::Emitter& y, const char* key, const std::array<T, 4>& values, Format format) {
  y << YAML::Key << key << YAML::Value << YAML::BeginMap;
  for (int leg = 0; leg < 4; ++leg)
    y << YAML::Key << kLegNames[leg] << YAML::Value << format(values[leg]);
  y << YAML::EndMap;
}

}  // namespace

std::string format_summary(const std::string& scenario_name, const sim::Summary& s,
                           const SummaryExtras& extras) {
  YAML::Emitter y;
  auto line = [&](const std::string& key, const std::string& value) {
    y << YAML::Key << key << YAML::Value << value;
  };
  auto number = [](double v) { return num(v); };
  auto integer = [](int v) { return std::to_string(v); };
  y << YAML::BeginMap;
  y << YAML::Key << "scenario" << YAML::Value;
  emit_string(y, scenario_name);
  line("duration", num(s.duration));
  line("mass", num(s.mass));
  line("distance", num(s.distance));
  line("mean_speed", num(s.mean_speed));
  line("steady_speed", num(s.steady_speed));
  y << YAML::Key << "fell" << YAML::Value << s.fell;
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
  y << YAML::Key << "torso_ax_range" << YAML::Value << YAML::Flow << YAML::BeginSeq
    << num(s.torso_ax_min) << num(s.torso_ax_max) << YAML::EndSeq;
  line("torso_height_mean", num(s.torso_height_mean));
  line("reference_height", num(s.reference_height));
  per_leg(y, "duty_factor", s.gait.duty_factor, number);
  per_leg(y, "grf_mean", s.grf_mean, number);
  line("stride_frequency", num(s.gait.stride_frequency));
  line("strides", std::to_string(s.gait.strides));
  y << YAML::Key << "phase_offset" << YAML::Value << YAML::BeginMap;
  for (int leg : {0, 1, 3})
    y << YAML::Key << kLegNames[leg] << YAML::Value << num(s.gait.phase_offset[leg]);
  y << YAML::EndMap;
  line("steps", std::to_string(s.steps));
  // The gait measures of the optimiser's objective (docs/configuration.md, "Outputs").
  line("survived_fraction", num(s.survived_fraction));
  line("cycle", num(s.cycle));
  line("stride_length", num(s.stride_length));
  per_leg(y, "swing_duration", s.swing_duration, number);
  per_leg(y, "foot_clearance", s.foot_clearance, number);
  per_leg(y, "short_liftoffs", s.short_liftoffs, integer);
  line("phase_error_max", num(s.phase_error_max));
  line("cost_of_transport", num(s.cost_of_transport));
  line("speed_fluctuation", num(s.speed_fluctuation));
  line("pitch_fluctuation", num(s.pitch_fluctuation));
  line("forward_window_fraction", num(s.forward_window_fraction));
  y << YAML::EndMap;
  return emitted_text(y);
}

}  // namespace felis::scenarios
