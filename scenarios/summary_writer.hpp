// summary.yaml: the contract's keys (see docs/configuration.md, "Outputs").
#pragma once

#include <string>

#include "engine/sim/episode.hpp"

namespace felis::scenarios {

// Extra top-level entries (key: value, already formatted) appended after the standard ones.
struct SummaryExtras {
  std::vector<std::pair<std::string, std::string>> entries;
};

std::string format_summary(const std::string& scenario_name, const sim::Summary& s,
                           const SummaryExtras& extras = {});

}  // namespace felis::scenarios
