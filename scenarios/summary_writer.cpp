#include "scenarios/summary_writer.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

namespace felis::scenarios {
namespace {

// The shortest text that reads back as the same double (std::to_chars), in YAML's spelling of
// the non-finite values.
std::string num(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  return std::string(buffer, end);
}

// A name that a YAML reader would take for something other than a string (a number, a bool,
// null, ...) or that holds characters beyond letters, digits, '_', '-' and '.': double-quoted.
// The emitter would quote the special characters itself, but not "123" or "yes".
bool needs_quotes(const std::string& name) {
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return true;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.')
      return true;
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* word : {"true", "false", "yes", "no", "on", "off", "y", "n", "null"})
    if (lower == word) return true;
  return false;
}

constexpr const char* kLegs[4] = {"LF", "RF", "LH", "RH"};

template <typename T, typename Format>
void per_leg(YAML::Emitter& y, const char* key, const std::array<T, 4>& values, Format format) {
  y << YAML::Key << key << YAML::Value << YAML::BeginMap;
  for (int leg = 0; leg < 4; ++leg)
    y << YAML::Key << kLegs[leg] << YAML::Value << format(values[leg]);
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
  if (needs_quotes(scenario_name)) y << YAML::DoubleQuoted;
  y << scenario_name;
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
    y << YAML::Key << kLegs[leg] << YAML::Value << num(s.gait.phase_offset[leg]);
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
  line("forward_window_fraction", num(s.forward_window_fraction));
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

}  // namespace felis::scenarios
