// metrics.yaml of `felis figures`: comparing a fresh file with the committed one (`--check`).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace felis::scenarios {

// Two numbers agree when |fresh - committed| <= absolute + relative * |committed|. Runs are
// deterministic on one build, so these only absorb compiler / library rounding differences.
struct MetricTolerance {
  double relative = 0.02;  // fraction of the committed value; default 0.02 (2 %)
  double absolute = 1e-3;  // in the metric's own unit (m, m/s, m/s^2, ...); default 0.001
};

// Every scalar of a YAML file by its dotted path ("gaits.walk.mean_speed"; sequence items by
// index, "optimization.generations.0"). Throws std::runtime_error naming the file on a YAML error.
std::map<std::string, std::string> flatten_yaml_file(const std::filesystem::path& file);

// The tolerance stored in a metrics file (`check_tolerance: {relative, absolute}`), or `fallback`
// for what it does not state.
MetricTolerance stored_tolerance(const std::map<std::string, std::string>& metrics,
                                 MetricTolerance fallback = {});

// One line per disagreement: a key present in only one file, a number outside the tolerance
// (both values and the allowed difference), or a different non-numeric value (exact match needed:
// booleans such as `fell`, names). The `check_tolerance` entries themselves are not compared.
std::vector<std::string> compare_metrics(const std::map<std::string, std::string>& committed,
                                         const std::map<std::string, std::string>& fresh,
                                         const MetricTolerance& tolerance);

}  // namespace felis::scenarios
