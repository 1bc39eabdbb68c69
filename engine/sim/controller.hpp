// What drives the body: anything that turns sensor readings into joint torques.
// A muscle-driven controller owns its muscles: it computes stimulations, steps the muscles and
// returns their joint torques, so the episode loop stays the same for every controller.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/body/model_spec.hpp"
#include "engine/body/sensors.hpp"

namespace felis::sim {

using JointTorques = std::array<double, body::kNumJoints>;

class Controller {
 public:
  virtual ~Controller() = default;
  // Called once before the first step with the initial sensor readings.
  virtual void reset(const body::Sensors& sensors) = 0;
  // Called every physics step: write the actuator torque of every joint (N m).
  virtual void update(const body::Sensors& sensors, double dt, JointTorques& torques) = 0;
  // Extra recorded signals (muscle stimulations, RG outputs, ...): names fixed after construction,
  // values read after each update.
  virtual std::vector<std::string> channel_names() const { return {}; }
  virtual void channel_values(std::vector<double>& out) const { out.clear(); }
  // The controller's own stance/swing decision per leg, when it makes one (then it is what
  // `<leg>_stance` records); nullptr: the episode decides from the foot forces.
  virtual const std::array<bool, body::kNumLegs>* stance_flags() const { return nullptr; }
  // The current stimulation of every muscle (eq 30's S); empty for torque controllers.
  virtual void stimulations(std::vector<double>& out) const { out.clear(); }
};

// No actuation: the passive body (joint limits and knee–ankle coupling only).
class PassiveController final : public Controller {
 public:
  void reset(const body::Sensors&) override {}
  void update(const body::Sensors&, double, JointTorques& torques) override { torques.fill(0.0); }
};

}  // namespace felis::sim
