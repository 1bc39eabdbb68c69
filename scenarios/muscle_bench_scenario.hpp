// `kind: muscle` scenarios: one muscle on a test bench, characterised the way OpenSim users do.
//   kind: muscle
//   name: iso
//   duration: 1.5
//   timestep: 0.0005
//   muscle: {f_max: 100, l_opt: 0.1, l_slack: 0.2, v_max: 12}
//   protocol: {type: isometric, l_mtu: 0.308, stimulation: 1.0}
//   (or {type: isokinetic, l_mtu_start: ..., velocity: ..., stimulation: ...})
// Writes timeseries.csv (t, stim, act, l_mtu, l_ce, v_ce, force), summary.yaml, and the muscle's
// force-length / force-velocity curves (curves_fl.csv, curves_fv.csv, plotted in curves.png)
// measured on the same MTU.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/muscle/bench_protocol.hpp"

namespace felis::scenarios {

struct MuscleBenchSpec {
  std::filesystem::path file;
  std::string name;
  double duration = 1.0;     // s
  double timestep = 0.0005;  // s
  int record_every = 1;
  muscle::MuscleParams muscle;
  muscle::BenchProtocol protocol;
  bool curves = true;  // also measure the force-length and force-velocity curves
};

// Whether a YAML file is a `kind: muscle` scenario.
bool is_muscle_bench(const std::filesystem::path& file);
MuscleBenchSpec load_muscle_bench(const std::filesystem::path& file,
                                  const std::vector<std::string>& overrides = {});
// Runs the bench and writes its outputs into out_dir; returns the final sample.
muscle::BenchSample run_muscle_bench_scenario(const MuscleBenchSpec& spec,
                                              const std::filesystem::path& out_dir);

}  // namespace felis::scenarios
