// mujoco_compare: the same recorded joint torques replayed on the cat in Bullet (CatBody, as
// `felis bench`'s replay) and in MuJoCo (the exported MJCF), in the same run; prints both step
// rates and their ratio as YAML (docs/performance.md, "MuJoCo side by side").
//
// Run: build/bench/mujoco_compare configs/walk.yaml [--steps 5000] [--repeats 5]
//
// The torques come from one untimed run of the scenario's controller on the Bullet cat. Replayed
// open loop, Bullet retraces that run exactly; MuJoCo's cat, a different engine, drifts away from
// it (the report gives both cats' final torso positions), so its contacts are its own. Hence a
// second pair of rates on matched states: zero torques, both cats collapse and lie ("bare", as
// `felis bench`'s bare_steps_per_s).
#include <mujoco/mujoco.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

#include "bench/mujoco/mujoco_cat.hpp"
#include "engine/body/cat_body.hpp"
#include "scenarios/bench_parts.hpp"
#include "scenarios/config/config_error.hpp"
#include "scenarios/scenario_loader.hpp"

namespace {

using namespace felis;

// CPU seconds of this thread (as `felis bench`): waiting for a core on a shared machine is left
// out.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::string fixed(double v, int decimals) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

struct MujocoReplay {
  body::Vec3 torso{};
  double mean_contacts = 0.0;
};

// The recorded torques on a fresh MuJoCo cat from the scenario's start.
MujocoReplay replay_in_mujoco(const mujoco::MujocoModel& model,
                              const scenarios::StepRecording& recording) {
  mujoco::MujocoCat cat(model);
  long contacts = 0;
  for (const sim::JointTorques& t : recording.torques) {
    cat.set_joint_torques(t);
    cat.step();
    contacts += cat.contacts();
  }
  return {cat.torso_position(), static_cast<double>(contacts) / recording.steps()};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Replay the same joint torques in Bullet and MuJoCo; print both step rates"};
  std::string scenario_file = "configs/walk.yaml";
  long steps = 5000;
  int repeats = 5;
  app.add_option("scenario", scenario_file, "Scenario YAML")->capture_default_str();
  app.add_option("--steps", steps, "Physics steps replayed per timed run")->capture_default_str();
  app.add_option("--repeats", repeats, "Timed rounds (each: Bullet, then MuJoCo); medians")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  steps = std::max(1L, steps);
  repeats = std::max(1, repeats);

  try {
    const scenarios::ScenarioSpec spec = scenarios::load_scenario(scenario_file);
    const scenarios::StepRecording recording = scenarios::record_full_run(spec, steps);
    const mujoco::MujocoModel mujoco_model(spec.episode.model, spec.episode.world);
    const mujoco::MujocoModel pyramidal_model(spec.episode.model, spec.episode.world, true);

    // The rounds alternate the engines, and the ratio is the median of the rounds' ratios, so
    // that a change of load on the machine hits both sides of a ratio alike.
    scenarios::StepRecording zero;
    zero.torques.assign(steps, sim::JointTorques{});
    std::vector<double> bullet_seconds, mujoco_seconds, ratios;
    std::vector<double> bare_bullet_seconds, bare_mujoco_seconds, bare_ratios;
    std::vector<double> pyramidal_ratios, bare_pyramidal_ratios;
    double bullet_x = 0.0;
    MujocoReplay mujoco_run;
    for (int r = 0; r < repeats; ++r) {
      double start = thread_cpu_seconds();
      bullet_x = scenarios::replay_physics(spec, recording);
      bullet_seconds.push_back(thread_cpu_seconds() - start);
      start = thread_cpu_seconds();
      mujoco_run = replay_in_mujoco(mujoco_model, recording);
      mujoco_seconds.push_back(thread_cpu_seconds() - start);
      ratios.push_back(bullet_seconds.back() / mujoco_seconds.back());
      start = thread_cpu_seconds();
      replay_in_mujoco(pyramidal_model, recording);
      pyramidal_ratios.push_back(bullet_seconds.back() / (thread_cpu_seconds() - start));
      start = thread_cpu_seconds();
      scenarios::replay_physics(spec, zero);
      bare_bullet_seconds.push_back(thread_cpu_seconds() - start);
      start = thread_cpu_seconds();
      replay_in_mujoco(mujoco_model, zero);
      bare_mujoco_seconds.push_back(thread_cpu_seconds() - start);
      bare_ratios.push_back(bare_bullet_seconds.back() / bare_mujoco_seconds.back());
      start = thread_cpu_seconds();
      replay_in_mujoco(pyramidal_model, zero);
      bare_pyramidal_ratios.push_back(bare_bullet_seconds.back() / (thread_cpu_seconds() - start));
    }
    // Where the recorded (= Bullet-replayed) run ended, for comparison with MuJoCo's replay.
    body::CatBody bullet(spec.episode.model, spec.episode.world);
    for (const sim::JointTorques& t : recording.torques) {
      bullet.set_joint_torques(t);
      bullet.step();
    }
    const body::Vec3 bullet_torso = bullet.sensors().torso_position;

    const double bullet_rate = steps / median(bullet_seconds);
    const double mujoco_rate = steps / median(mujoco_seconds);
    std::string y;
    y += "scenario: " + spec.file.string() + "\n";
    y += "timestep: " + std::to_string(spec.episode.world.timestep) + "\n";
    y += "steps_per_run: " + std::to_string(steps) + "\n";
    y += "runs: " + std::to_string(repeats) + "  # medians, one core, thread CPU time\n";
    y += "mujoco_version: " + std::to_string(mj_version()) + "\n";
    y += "bullet_steps_per_s: " + fixed(bullet_rate, 0) +
         "  # CatBody, the recorded torques (felis bench's replay)\n";
    y += "mujoco_steps_per_s: " + fixed(mujoco_rate, 0) + "  # the exported MJCF, same torques\n";
    y += "mujoco_over_bullet: " + fixed(median(ratios), 3) + "  # median of the rounds' ratios\n";
    y += "mujoco_pyramidal_over_bullet: " + fixed(median(pyramidal_ratios), 3) +
         "  # MuJoCo's default friction cone instead of the exported elliptic one\n";
    y += "bare_bullet_steps_per_s: " + fixed(steps / median(bare_bullet_seconds), 0) +
         "  # zero torques: both cats collapse and lie\n";
    y += "bare_mujoco_steps_per_s: " + fixed(steps / median(bare_mujoco_seconds), 0) + "\n";
    y += "bare_mujoco_over_bullet: " + fixed(median(bare_ratios), 3) + "\n";
    y += "bare_mujoco_pyramidal_over_bullet: " + fixed(median(bare_pyramidal_ratios), 3) + "\n";
    y += "bullet_final_torso: [" + fixed(bullet_torso[0], 4) + ", " + fixed(bullet_torso[1], 4) +
         ", " + fixed(bullet_torso[2], 4) + "]  # m, x y z\n";
    y += "mujoco_final_torso: [" + fixed(mujoco_run.torso[0], 4) + ", " +
         fixed(mujoco_run.torso[1], 4) + ", " + fixed(mujoco_run.torso[2], 4) +
         "]  # open loop: MuJoCo's cat drifts from Bullet's\n";
    y += "mujoco_mean_contacts: " + fixed(mujoco_run.mean_contacts, 2) + "\n";
    // The timed replays and this one retrace the same run (Bullet is deterministic).
    y += std::string("bullet_replays_identical: ") +
         (bullet_x == bullet_torso[0] ? "true" : "false") + "\n";
    std::cout << y;
    return 0;
  } catch (const config::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mujoco_compare: error: " << e.what() << "\n";
    return 1;
  }
}
