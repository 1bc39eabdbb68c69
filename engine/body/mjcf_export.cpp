#include "engine/body/mjcf_export.hpp"

#include <charconv>
#include <cmath>

namespace felis::body {
namespace {

// Shortest text that reads back as the same double (the document carries the model exactly).
std::string num(double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

std::string nums(std::initializer_list<double> values) {
  std::string s;
  for (double v : values) s += (s.empty() ? "" : " ") + num(v);
  return s;
}

std::string indent(int depth) { return std::string(2 * depth, ' '); }

// Same inertias as CatBody (cat_body.cpp): a solid cylinder per segment, a solid box torso.
std::string segment_inertia(const SegmentSpec& s) {
  const double transverse = s.mass * (3.0 * s.radius * s.radius + s.length * s.length) / 12.0;
  const double axial = 0.5 * s.mass * s.radius * s.radius;
  return nums({transverse, transverse, axial});
}

std::string box_inertia(double mass, const Vec3& size) {
  return nums({mass * (size[1] * size[1] + size[2] * size[2]) / 12.0,
               mass * (size[0] * size[0] + size[2] * size[2]) / 12.0,
               mass * (size[0] * size[0] + size[1] * size[1]) / 12.0});
}

bool wide_pad(const LegSpec& leg) { return leg.foot_width > 2.0 * leg.foot_radius; }

// The foot pad geom at the foot's distal end (0, 0, -length), or "" when the pad lies inside the
// foot capsule's end cap. A wide pad's axis is the torso's y axis seen from the splayed leg's frame
// at zero pitch: (0, cos splay, -side sin splay), as CatBody's pad_rotation.
std::string pad_geom(const LegSpec& leg, const std::string& name, const std::string& contact,
                     int depth) {
  const SegmentSpec& foot = leg.segments[kJointsPerLeg - 1];
  if (!wide_pad(leg) && leg.foot_radius <= foot.radius) return "";
  const std::string head = indent(depth) + "<geom name=\"" + name + "_pad\" ";
  if (!wide_pad(leg))
    return head + "type=\"sphere\" pos=\"" + nums({0, 0, -foot.length}) + "\" size=\"" +
           num(leg.foot_radius) + "\"" + contact + "/>\n";
  const double half = 0.5 * (leg.foot_width - 2.0 * leg.foot_radius);
  const double ay = std::cos(leg.splay), az = -leg_side(leg) * std::sin(leg.splay);
  return head + "type=\"capsule\" fromto=\"" +
         nums({0, -half * ay, -foot.length - half * az, 0, half * ay, -foot.length + half * az}) +
         "\" size=\"" + num(leg.foot_radius) + "\"" + contact + "/>\n";
}

}  // namespace

std::string mjcf_body_name(int leg, int k) {
  static constexpr std::array<const char*, 3> fore{"upper_arm", "forearm", "paw"};
  static constexpr std::array<const char*, 3> hind{"thigh", "shank", "foot"};
  return std::string(kLegNames[leg]) + "_" + (is_forelimb(leg) ? fore[k] : hind[k]);
}

std::string mjcf_joint_name(int leg, int k) {
  return std::string(kLegNames[leg]) + "_" + joint_name(leg, k);
}

std::string mjcf_document(const ModelSpec& model, const WorldSpec& world) {
  // Cat geoms collide with the ground only (contype 1 vs the ground's conaffinity 1; no cat geom
  // has conaffinity), as CatBody's collision groups. condim 3: sliding friction, no rolling.
  const std::string contact =
      " contype=\"1\" conaffinity=\"0\" condim=\"3\" friction=\"" + num(world.friction) + "\"";
  std::string x;
  x += "<!-- felis: the cat \"" + model.name + "\" for MuJoCo (felis export --mjcf).\n";
  x += "     Joint limits: felis applies a spring beyond each range (limit_stiffness, N m/rad);\n";
  x += "     MuJoCo's limit constraint below is stiffer. ctrl[j] = torque on joint j (N m). -->\n";
  if (world.linear_damping != 0.0 || world.angular_damping != 0.0)
    x += "<!-- not exported: Bullet base damping linear " + num(world.linear_damping) +
         ", angular " + num(world.angular_damping) + " (no MuJoCo counterpart) -->\n";
  x += "<mujoco model=\"" + model.name + "\">\n";
  x += "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  // Elliptic cone: the Coulomb cone, which Bullet's friction along the sliding direction follows
  // (MuJoCo's default pyramid is an approximation of it).
  x += "  <option timestep=\"" + num(world.timestep) + "\" gravity=\"" +
       nums({0, 0, -world.gravity}) + "\" integrator=\"Euler\" cone=\"elliptic\"/>\n";
  x += "  <worldbody>\n";
  // The ground: Bullet's plane normal (-sin slope, 0, cos slope) is +z turned by -slope about y.
  x += "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" axisangle=\"" +
       nums({0, 1, 0, -world.slope}) +
       "\" contype=\"0\" conaffinity=\"1\" condim=\"3\" friction=\"" + num(world.friction) +
       "\"/>\n";
  const double start_height = standing_torso_height(model) + world.drop_height;
  x += "    <body name=\"" + std::string(kMjcfTorsoName) + "\" pos=\"" +
       nums({0, 0, start_height}) + "\">\n";
  x += "      <freejoint name=\"torso_free\"/>\n";
  x += "      <inertial pos=\"0 0 0\" mass=\"" + num(model.torso.mass) + "\" diaginertia=\"" +
       box_inertia(model.torso.mass, model.torso.size) + "\"/>\n";
  x += "      <geom name=\"torso\" type=\"box\" size=\"" +
       nums({0.5 * model.torso.size[0], 0.5 * model.torso.size[1], 0.5 * model.torso.size[2]}) +
       "\"" + contact + "/>\n";
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegSpec& spec = model.legs[leg];
    for (int k = 0; k < kJointsPerLeg; ++k) {
      const SegmentSpec& seg = spec.segments[k];
      const JointSpec& joint = spec.joints[k];
      const int depth = 3 + k;
      const std::string name = mjcf_body_name(leg, k);
      // The body frame is at the proximal joint: the attachment on the torso, or the parent's
      // distal end. The first segment carries the splay, a roll of side x splay about x.
      const Vec3 pos = k == 0 ? spec.attachment : Vec3{0, 0, -spec.segments[k - 1].length};
      x += indent(depth) + "<body name=\"" + name + "\" pos=\"" + nums({pos[0], pos[1], pos[2]}) +
           "\"";
      if (k == 0 && spec.splay != 0.0)
        x += " axisangle=\"" + nums({1, 0, 0, leg_side(spec) * spec.splay}) + "\"";
      x += ">\n";
      x += indent(depth + 1) + "<joint name=\"" + mjcf_joint_name(leg, k) +
           "\" type=\"hinge\" pos=\"0 0 0\" axis=\"0 1 0\" limited=\"true\" range=\"" +
           nums({joint.lower, joint.upper}) + "\"/>\n";
      x += indent(depth + 1) + "<inertial pos=\"" + nums({0, 0, -0.5 * seg.length}) + "\" mass=\"" +
           num(seg.mass) + "\" diaginertia=\"" + segment_inertia(seg) + "\"/>\n";
      x += indent(depth + 1) + "<geom name=\"" + name + "\" type=\"capsule\" fromto=\"" +
           nums({0, 0, 0, 0, 0, -seg.length}) + "\" size=\"" + num(seg.radius) + "\"" + contact +
           "/>\n";
      if (k == kJointsPerLeg - 1) x += pad_geom(spec, name, contact, depth + 1);
    }
    for (int k = kJointsPerLeg - 1; k >= 0; --k) x += indent(3 + k) + "</body>\n";
  }
  x += "    </body>\n";
  x += "  </worldbody>\n";
  if (model.knee_ankle.enabled) {
    x += "  <tendon>\n";
    for (int leg : {LH, RH}) {
      const KneeAnkleCouplingSpec& c = model.knee_ankle;
      x += "    <fixed name=\"" + std::string(kLegNames[leg]) + "_knee_ankle\" stiffness=\"" +
           num(c.stiffness) + "\" damping=\"" + num(c.damping) + "\" springlength=\"" +
           num(c.q_ref) + "\">\n";
      x += "      <joint joint=\"" + mjcf_joint_name(leg, 1) + "\" coef=\"1\"/>\n";
      x += "      <joint joint=\"" + mjcf_joint_name(leg, 2) + "\" coef=\"1\"/>\n";
      x += "    </fixed>\n";
    }
    x += "  </tendon>\n";
  }
  x += "  <actuator>\n";
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int k = 0; k < kJointsPerLeg; ++k)
      x += "    <motor name=\"" + mjcf_joint_name(leg, k) + "\" joint=\"" +
           mjcf_joint_name(leg, k) + "\" gear=\"1\"/>\n";
  x += "  </actuator>\n";
  // qpos: torso position, torso quaternion (w x y z), then the joints in the order above (3 * leg
  // + k); qvel: torso linear velocity (world), angular velocity, joint velocities.
  std::string qpos = nums({0, 0, start_height, 1, 0, 0, 0});
  std::string qvel =
      nums({world.start_velocity[0], world.start_velocity[1], world.start_velocity[2], 0, 0, 0});
  for (const LegSpec& spec : model.legs)
    for (const JointSpec& joint : spec.joints) {
      qpos += " " + num(joint.reference);
      qvel += " 0";
    }
  x += "  <keyframe>\n";
  x += "    <key name=\"" + std::string(kMjcfStartKey) + "\" qpos=\"" + qpos + "\" qvel=\"" + qvel +
       "\"/>\n";
  x += "  </keyframe>\n";
  x += "</mujoco>\n";
  return x;
}

}  // namespace felis::body
