#include "scenarios/model_loader.hpp"

#include <cmath>

#include "scenarios/config/document.hpp"
#include "scenarios/config/overrides.hpp"
#include "scenarios/muscle_loader.hpp"

namespace felis::scenarios {
namespace {

using config::MapReader;
using config::Range;

double radians(double degrees) { return degrees * M_PI / 180.0; }

constexpr std::array<const char*, 3> kForelimbSegments{"upper_arm", "forearm", "paw"};
constexpr std::array<const char*, 3> kHindlimbSegments{"thigh", "shank", "foot"};

// One limb type (forelimb or hindlimb) as written in the file, before mirroring to both sides.
body::LegSpec read_limb(MapReader limb, bool forelimb) {
  body::LegSpec leg;
  leg.forelimb = forelimb;
  leg.attachment = limb.numbers<3>("attachment");
  leg.foot_radius = limb.number_in("foot_radius", 0.008, Range::above(0.0));
  leg.foot_width = limb.number_in("foot_width", 0.0, Range::closed(0.0, 0.1));
  leg.splay = radians(limb.number_in("splay_deg", 0.0, Range::closed(0.0, 30.0)));
  MapReader segments = limb.map("segments");
  MapReader joints = limb.map("joints");
  for (int k = 0; k < 3; ++k) {
    const char* segment_name = forelimb ? kForelimbSegments[k] : kHindlimbSegments[k];
    MapReader s = segments.map(segment_name);
    body::SegmentSpec& seg = leg.segments[k];
    seg.name = segment_name;
    seg.length = s.number_in("length", Range::above(0.0));
    seg.radius = s.number_in("radius", Range::above(0.0));
    seg.mass = s.number_in("mass", Range::above(0.0));

    const char* joint_name = forelimb ? body::kForelimbJointNames[k] : body::kHindlimbJointNames[k];
    MapReader j = joints.map(joint_name);
    body::JointSpec& joint = leg.joints[k];
    joint.name = joint_name;
    joint.reference = radians(j.number_in("reference_deg", Range::closed(-180, 180)));
    const std::array<double, 2> range = j.numbers<2>("range_deg");
    if (!(range[0] < range[1])) j.fail("range_deg", "expected [lower, upper] with lower < upper");
    if (j.number("reference_deg") < range[0] || j.number("reference_deg") > range[1])
      j.fail("reference_deg", "expected the reference angle inside range_deg");
    joint.lower = radians(range[0]);
    joint.upper = radians(range[1]);
    joint.limit_stiffness =
        j.number_in("limit_stiffness", joint.limit_stiffness, Range::at_least(0));
    joint.limit_damping = j.number_in("limit_damping", joint.limit_damping, Range::at_least(0));
  }
  return leg;
}

}  // namespace

body::ModelSpec read_model(MapReader& root) {
  body::ModelSpec model;
  model.name = root.string("name", "cat");
  MapReader torso = root.map("torso");
  model.torso.size = torso.numbers<3>("size");
  for (double s : model.torso.size)
    if (!(s > 0.0)) torso.fail("size", "expected three edge lengths > 0");
  model.torso.mass = torso.number_in("mass", Range::above(0.0));

  MapReader legs = root.map("legs");
  const body::LegSpec fore = read_limb(legs.map("forelimb"), true);
  const body::LegSpec hind = read_limb(legs.map("hindlimb"), false);
  for (int leg = 0; leg < body::kNumLegs; ++leg) {
    body::LegSpec spec = body::is_forelimb(leg) ? fore : hind;
    spec.name = body::kLegNames[leg];
    if (leg == body::RF || leg == body::RH) spec.attachment[1] = -spec.attachment[1];
    model.legs[leg] = spec;
  }

  MapReader coupling = root.optional_map("knee_ankle");
  model.knee_ankle.enabled = coupling.boolean("enabled", true);
  model.knee_ankle.stiffness = coupling.number_in("stiffness", 1.0, Range::at_least(0));
  model.knee_ankle.damping = coupling.number_in("damping", 0.01, Range::at_least(0));
  const double default_q_ref = hind.joints[1].reference + hind.joints[2].reference;
  model.knee_ankle.q_ref =
      coupling.has("q_ref_deg") ? radians(coupling.number("q_ref_deg")) : default_q_ref;
  return model;
}

body::ModelSpec load_model(const std::filesystem::path& file) {
  config::Document doc = config::Document::load(file);
  MapReader root = doc.root();
  body::ModelSpec model = read_model(root);
  root.ignore("muscles");
  root.finish();
  return model;
}

ModelFile load_model_file(const std::filesystem::path& file,
                          const std::vector<std::string>& model_overrides) {
  config::Document doc = config::Document::load(file);
  config::apply_nested_overrides(doc, model_overrides);
  MapReader root = doc.root();
  ModelFile model;
  model.body = read_model(root);
  model.muscles = read_muscles(root);
  root.finish();
  return model;
}

}  // namespace felis::scenarios
