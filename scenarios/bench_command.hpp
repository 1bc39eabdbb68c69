// `felis bench`: step rates of the simulator, printed as YAML.
#pragma once

#include <filesystem>
#include <string>

namespace felis::scenarios {

struct BenchOptions {
  std::filesystem::path scenario;  // the scenario whose model and controller are measured
  long steps = 5000;               // physics steps per timed run
  int repeats = 5;                 // timed runs; the median is reported
};

// Returns the YAML report.
std::string run_bench(const BenchOptions& options);

}  // namespace felis::scenarios
