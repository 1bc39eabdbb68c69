#include "scenarios/muscle_loader.hpp"

#include <cmath>

#include "engine/body/model_spec.hpp"
#include "scenarios/config/document.hpp"

namespace felis::scenarios {
namespace {

using config::MapReader;
using config::Range;

double radians(double degrees) { return degrees * M_PI / 180.0; }

int joint_index(MapReader& c, bool forelimb) {
  const std::string name = forelimb ? c.choice("joint", {"shoulder", "elbow", "wrist"})
                                    : c.choice("joint", {"hip", "knee", "ankle"});
  for (int k = 0; k < 3; ++k)
    if (name == (forelimb ? body::kForelimbJointNames[k] : body::kHindlimbJointNames[k])) return k;
  return 0;
}

muscle::MuscleGeometry read_geometry(MapReader& m, bool forelimb, double rho) {
  muscle::MuscleGeometry g;
  std::vector<MapReader> crossings = m.list_of_maps("crossings");
  if (crossings.empty() || crossings.size() > 2)
    m.fail("crossings", "expected one or two joint crossings");
  g.num_crossings = static_cast<int>(crossings.size());
  for (std::size_t i = 0; i < crossings.size(); ++i) {
    MapReader& c = crossings[i];
    muscle::JointCrossing& x = g.crossings[i];
    x.joint = joint_index(c, forelimb);
    x.r = c.number_in("r", Range::above(0.0));
    x.arm = c.choice("arm", "constant", {"constant", "cosine"}) == "cosine"
                ? muscle::MomentArmKind::cosine
                : muscle::MomentArmKind::constant;
    x.phi_ref = radians(c.number_in("phi_ref_deg", Range::closed(-180, 180)));
    x.phi_max =
        radians(c.number_in("phi_max_deg", c.number("phi_ref_deg"), Range::closed(-180, 180)));
    x.rho = c.number_in("rho", rho, Range::above(0.0));
    const int sign = c.integer("sign");
    if (sign != 1 && sign != -1) c.fail("sign", "expected +1 or -1");
    x.sign = sign;
  }
  if (g.num_crossings == 2 && g.crossings[0].joint == g.crossings[1].joint)
    m.fail("crossings", "expected two different joints");
  g.l_ref = m.number_in("l_ref", 0.0, Range::at_least(0.0));
  return g;
}

}  // namespace

muscle::MuscleParams read_muscle_params(MapReader& m) {
  muscle::MuscleParams p;
  p.f_max = m.number_in("f_max", Range::above(0.0));
  p.l_opt = m.number_in("l_opt", Range::above(0.0));
  p.l_slack = m.number_in("l_slack", Range::above(0.0));
  p.v_max = m.number_in("v_max", Range::above(0.0));
  p.tau_act = m.number_in("tau_act", p.tau_act, Range::above(0.0));
  p.tau_deact = m.number_in("tau_deact", p.tau_deact, Range::above(0.0));
  return p;
}

std::optional<muscle::MuscleSetSpec> load_muscles(const std::filesystem::path& model_file) {
  config::Document doc = config::Document::load(model_file);
  MapReader root = doc.root();
  return read_muscles(root);
}

std::optional<muscle::MuscleSetSpec> read_muscles(MapReader& root) {
  if (!root.has("muscles")) return std::nullopt;
  MapReader muscles = root.map("muscles");
  MapReader limbs[2] = {muscles.map("forelimb"), muscles.map("hindlimb")};
  // Read each limb type once, then mirror to both sides.
  std::vector<muscle::MuscleSpec> per_type[2];
  for (int type = 0; type < 2; ++type) {
    const bool forelimb = type == 0;
    const int count = forelimb ? muscle::kMusclesPerForelimb : muscle::kMusclesPerHindlimb;
    for (int k = 0; k < count; ++k) {
      const char* name =
          forelimb ? muscle::kForelimbMuscleNames[k] : muscle::kHindlimbMuscleNames[k];
      MapReader m = limbs[type].map(name);
      muscle::MuscleSpec spec;
      spec.name = name;
      spec.params = read_muscle_params(m);
      const double rho = m.number_in("rho", 1.0, Range::above(0.0));
      spec.geometry = read_geometry(m, forelimb, rho);
      per_type[type].push_back(spec);
    }
  }
  muscles.finish();
  muscle::MuscleSetSpec set;
  for (int leg = 0; leg < muscle::kNumLegs; ++leg)
    for (muscle::MuscleSpec spec : per_type[muscle::leg_is_forelimb(leg) ? 0 : 1]) {
      spec.leg = leg;
      set.muscles.push_back(spec);
    }
  return set;
}

}  // namespace felis::scenarios
