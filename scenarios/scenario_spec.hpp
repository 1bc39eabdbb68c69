// A scenario as typed data: what `felis run` executes. Filled from YAML by scenario_loader.
// Every option and its default is listed in docs/configuration.md.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "engine/muscle/muscle_set.hpp"
#include "engine/sim/episode.hpp"
#include "engine/sim/muscle_stand_controller.hpp"
#include "engine/sim/posture_controller.hpp"
#include "engine/sim/reflex_cpg_controller.hpp"

namespace felis::scenarios {

// The CPG input of a gait scenario: what changes between walk, slow walk and trot.
struct CpgInputSpec {
  std::string gait = "walk";   // coupling pattern: walk | trot | pace | bound
  double period = 0.0;         // s, settled RG period; 0 keeps the neurons' own time scale
  double drive = 1.0;          // c, tonic drive of the RG neurons (amplitude)
  double coupling_gain = 0.2;  // inter-leg coupling weight
  double feedback_gain = 0.0;  // foot-contact entrainment of the RG (0 = off)
  // Fraction of the RG cycle in the extensor (stance) phase; 0.5 (default) = the symmetric
  // half-centre. Other values set RhythmNetworkSpec::extensor_bias (phase_shaping.hpp).
  double stance_fraction = 0.5;
};

struct ControllerSpec {
  std::string type = "posture";        // posture | none | muscle_stand | reflex
  sim::PostureGains posture;           // type: posture
  sim::MuscleStandGains muscle_stand;  // type: muscle_stand
  std::filesystem::path params_file;   // type: reflex, `params`
  CpgInputSpec cpg;                    // type: reflex
  sim::ReflexCpgSpec reflex;           // type: reflex, assembled from params + cpg
};

struct OutputSpec {
  bool timeseries = true;       // timeseries.csv
  bool summary = true;          // summary.yaml
  bool plots = false;           // gnuplot figures (torso, torque, gait, ...)
  bool snapshots = false;       // snapshots.png
  bool video = false;           // video.mp4
  int snapshot_count = 8;       // frames in the snapshot strip
  double video_fps = 30.0;      // frames per second, real-time length
  std::string camera = "side";  // side | front | oblique
  int width = 640;              // px, video and snapshot frame width; default 640
  int height = 480;             // px, video and snapshot frame height; default 480
  int snapshot_rows = 1;        // rows of the snapshot strip; default 1 (one row, like Fig. 6)
  int snapshot_downsample = 2;  // each strip frame shrunk by this factor; default 2 (320x240)
};

struct ScenarioSpec {
  std::filesystem::path file;        // the scenario file itself
  std::string name;                  // default output folder results/runs/<name>/
  std::filesystem::path model_file;  // resolved relative to the scenario file
  sim::EpisodeSpec episode;
  std::optional<muscle::MuscleSetSpec> muscles;  // the model's `muscles` block
  ControllerSpec controller;
  OutputSpec output;
};

}  // namespace felis::scenarios
