// felis.Episode: one episode stepped from Python (engine/sim/stepped_episode.hpp underneath).
#include <pybind11/stl.h>

#include "engine/sim/stepped_episode.hpp"
#include "python/bindings.hpp"
#include "python/conversions.hpp"
#include "scenarios/controller_factory.hpp"

namespace felis::python {
namespace {

class Episode {
 public:
  explicit Episode(std::shared_ptr<const scenarios::ScenarioSpec> spec)
      : spec_(std::move(spec)),
        controller_(scenarios::make_controller(*spec_)),
        episode_(std::make_unique<sim::SteppedEpisode>(spec_->episode, *controller_)) {
    channel_names_ = controller_->channel_names();
  }

  long step(long n) {
    py::gil_scoped_release release;
    return episode_->step(n);
  }

  // "torso", or "<leg>_<segment>" with the model's segment names (e.g. "LH_thigh").
  int part(const std::string& name) const {
    if (name == "torso") return 0;
    std::string known = "torso";
    for (int leg = 0; leg < body::kNumLegs; ++leg)
      for (int k = 0; k < body::kJointsPerLeg; ++k) {
        const std::string segment = spec_->episode.model.legs[leg].name + "_" +
                                    spec_->episode.model.legs[leg].segments[k].name;
        if (name == segment) return 1 + body::kJointsPerLeg * leg + k;
        known += ", " + segment;
      }
    throw py::value_error("felis.Episode.push: no body part '" + name + "' (one of: " + known +
                          ")");
  }

  void push(const std::string& body_part, const std::array<double, 3>& force, double duration) {
    if (!(duration >= 0.0)) throw py::value_error("felis.Episode.push: duration must be >= 0");
    episode_->push(part(body_part), force, duration);
  }

  py::dict state() const {
    const body::Sensors& s = episode_->body().sensors();
    py::dict out;
    out["time"] = s.time;
    std::vector<std::string> joints;
    for (int leg = 0; leg < body::kNumLegs; ++leg)
      for (int k = 0; k < body::kJointsPerLeg; ++k)
        joints.push_back(std::string(body::kLegNames[leg]) + "_" + body::joint_name(leg, k));
    out["joint_names"] = joints;
    out["joint_angle"] = to_array(s.joint_angle.data(), s.joint_angle.size());
    out["joint_velocity"] = to_array(s.joint_velocity.data(), s.joint_velocity.size());
    out["joint_torque"] =
        to_array(episode_->joint_torques().data(), episode_->joint_torques().size());
    const auto& passive = episode_->body().passive_torques();
    out["passive_torque"] = to_array(passive.data(), passive.size());
    out["torso_position"] = to_array(s.torso_position.data(), 3);
    out["torso_velocity"] = to_array(s.torso_velocity.data(), 3);
    out["torso_roll"] = s.torso_roll;
    out["torso_pitch"] = s.torso_pitch;
    out["torso_yaw"] = s.torso_yaw;
    out["foot_force"] = to_array(s.foot_force.data(), s.foot_force.size());
    py::list feet;
    for (const auto& p : s.foot_position) feet.append(to_array(p.data(), 3));
    out["foot_position"] = feet;
    const std::array<bool, 4>& stance = episode_->stance();
    out["stance"] = std::vector<bool>(stance.begin(), stance.end());
    out["non_foot_contact"] = s.non_foot_contact;
    // The controller's channels: muscle states (<muscle>_stim, _act, _force, _l_ce_norm) and
    // the CPG's outputs, as recorded in timeseries.csv.
    std::vector<double> values;
    controller_->channel_values(values);
    py::dict channels;
    for (std::size_t i = 0; i < channel_names_.size() && i < values.size(); ++i)
      channels[py::str(channel_names_[i])] = values[i];
    out["channels"] = channels;
    return out;
  }

  Result result() const {
    Result r;
    r.spec = spec_;
    r.episode = episode_->result();
    return r;
  }

  const sim::SteppedEpisode& episode() const { return *episode_; }

 private:
  std::shared_ptr<const scenarios::ScenarioSpec> spec_;
  std::unique_ptr<sim::Controller> controller_;
  std::unique_ptr<sim::SteppedEpisode> episode_;
  std::vector<std::string> channel_names_;
};

}  // namespace

void bind_episode(py::module_& m) {
  py::class_<Episode>(m, "Episode",
                      "One episode of a scenario advanced step by step; gives the same numbers "
                      "as felis.run.")
      .def(py::init([](const py::object& scenario, const py::object& overrides) {
             const RunRequest request = make_request(scenario, overrides);
             py::gil_scoped_release release;
             return std::make_unique<Episode>(load_request(request));
           }),
           py::arg("scenario"), py::arg("overrides") = py::none(),
           "Builds the body and controller of a Scenario or scenario file (with more overrides) "
           "and records the first sample.")
      .def("step", &Episode::step, py::arg("n") = 1,
           "Advances up to n physics steps (fewer at the end of the episode); returns the steps "
           "taken. Releases the GIL.")
      .def_property_readonly(
          "time", [](const Episode& e) { return e.episode().time(); }, "Simulated time, s.")
      .def_property_readonly(
          "steps", [](const Episode& e) { return e.episode().steps_taken(); },
          "Physics steps taken so far.")
      .def_property_readonly(
          "done", [](const Episode& e) { return e.episode().done(); },
          "True when the episode's duration is reached (or it fell with stop_on_fall).")
      .def("state", &Episode::state,
           "The body now: joint angles/velocities/torques, torso pose and velocity, foot forces "
           "and positions, stance, and the controller's channels (muscle states), as a dict.")
      .def("push", &Episode::push, py::arg("body"), py::arg("force"), py::arg("duration"),
           "Applies force (N, world frame [x, y, z]) at the centre of mass of body ('torso' or "
           "'<leg>_<segment>', e.g. 'LH_thigh') for the next round(duration / timestep) steps "
           "(at least one), replacing any push still running.")
      .def("result", &Episode::result,
           "A Result with the recording and summary of the steps taken so far.");
}

}  // namespace felis::python
