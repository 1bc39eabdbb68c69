// A scenario as typed data: what `felis run` executes. Filled from YAML by scenario_loader.
// Every option and its default is listed in docs/configuration.md.
#pragma once

#include <filesystem>
#include <string>

#include "engine/sim/episode.hpp"
#include "engine/sim/posture_controller.hpp"

namespace felis::scenarios {

struct ControllerSpec {
  std::string type = "posture";  // posture | none
  sim::PostureGains posture;     // type: posture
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
};

struct ScenarioSpec {
  std::filesystem::path file;        // the scenario file itself
  std::string name;                  // default output folder results/runs/<name>/
  std::filesystem::path model_file;  // resolved relative to the scenario file
  sim::EpisodeSpec episode;
  ControllerSpec controller;
  OutputSpec output;
};

}  // namespace felis::scenarios
