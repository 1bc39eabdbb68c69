#include "engine/body/mjcf_export.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "engine/body/test_model.hpp"

namespace felis::body {
namespace {

using testing::deg;
using testing::test_cat;

// A tiny XML reader, enough for the exported document: elements with attributes, comments.
struct Element {
  std::string tag;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<std::unique_ptr<Element>> children;
  const Element* parent = nullptr;

  bool has(const std::string& name) const {
    for (const auto& a : attributes)
      if (a.first == name) return true;
    return false;
  }
  const std::string& at(const std::string& name) const {
    for (const auto& a : attributes)
      if (a.first == name) return a.second;
    throw std::runtime_error("<" + tag + "> has no attribute " + name);
  }
  std::vector<double> numbers(const std::string& name) const {
    std::vector<double> out;
    std::istringstream in(at(name));
    for (double v; in >> v;) out.push_back(v);
    return out;
  }
  double number(const std::string& name) const { return numbers(name).at(0); }
};

std::unique_ptr<Element> parse_xml(const std::string& text) {
  auto root = std::make_unique<Element>();
  Element* current = root.get();
  size_t i = 0;
  while ((i = text.find('<', i)) != std::string::npos) {
    if (text.compare(i, 4, "<!--") == 0) {
      i = text.find("-->", i);
      if (i == std::string::npos) throw std::runtime_error("unclosed comment");
      continue;
    }
    const size_t end = text.find('>', i);
    if (end == std::string::npos) throw std::runtime_error("unclosed tag");
    std::string inside = text.substr(i + 1, end - i - 1);
    i = end + 1;
    if (inside[0] == '/') {
      if (current->tag != inside.substr(1)) throw std::runtime_error("mismatched </" + inside);
      current = const_cast<Element*>(current->parent);
      continue;
    }
    const bool empty = inside.back() == '/';
    if (empty) inside.pop_back();
    auto element = std::make_unique<Element>();
    std::istringstream in(inside);
    in >> element->tag;
    std::string rest;
    std::getline(in, rest);
    for (size_t p = 0; (p = rest.find('=', p)) != std::string::npos;) {
      size_t name_start = rest.find_last_of(' ', p);
      const std::string name = rest.substr(name_start + 1, p - name_start - 1);
      const size_t open = rest.find('"', p), close = rest.find('"', open + 1);
      element->attributes.emplace_back(name, rest.substr(open + 1, close - open - 1));
      p = close + 1;
    }
    element->parent = current;
    Element* raw = element.get();
    current->children.push_back(std::move(element));
    if (!empty) current = raw;
  }
  if (current != root.get()) throw std::runtime_error("unclosed <" + current->tag + ">");
  return root;
}

void collect(const Element& e, const std::string& tag, std::vector<const Element*>& out) {
  if (e.tag == tag) out.push_back(&e);
  for (const auto& c : e.children) collect(*c, tag, out);
}
std::vector<const Element*> all(const Element& root, const std::string& tag) {
  std::vector<const Element*> out;
  collect(root, tag, out);
  return out;
}
const Element& named(const Element& root, const std::string& tag, const std::string& name) {
  for (const Element* e : all(root, tag))
    if (e->has("name") && e->at("name") == name) return *e;
  throw std::runtime_error("no <" + tag + " name=\"" + name + "\">");
}
const Element& child(const Element& e, const std::string& tag) {
  for (const auto& c : e.children)
    if (c->tag == tag) return *c;
  throw std::runtime_error("<" + e.tag + "> has no <" + tag + ">");
}

TEST(MjcfExport, DocumentIsWellFormedWithOneMujocoRoot) {
  const auto root = parse_xml(mjcf_document(test_cat(), WorldSpec{}));
  ASSERT_EQ(root->children.size(), 1u);
  EXPECT_EQ(root->children[0]->tag, "mujoco");
  EXPECT_EQ(all(*root, "body").size(), 13u);  // torso + 4 legs x 3 segments
  EXPECT_EQ(all(*root, "freejoint").size(), 1u);
  EXPECT_EQ(all(*root, "motor").size(), 12u);
}

TEST(MjcfExport, MassesSumToTheModelsTotal) {
  const auto root = parse_xml(mjcf_document(test_cat(), WorldSpec{}));
  double mass = 0.0;
  for (const Element* inertial : all(*root, "inertial")) mass += inertial->number("mass");
  // 3.3 + 2 * (0.092 + 0.043 + 0.0094) + 2 * (0.125 + 0.062 + 0.0175), summed by hand.
  EXPECT_NEAR(mass, 3.9978, 1e-12);
}

TEST(MjcfExport, InertiasAreSolidCylindersAndABoxAboutTheirCentres) {
  const auto root = parse_xml(mjcf_document(test_cat(), WorldSpec{}));
  // Thigh: L 0.104, r 0.019, m 0.125; its centre half-way down from the hip.
  const Element& thigh = child(named(*root, "body", "LH_thigh"), "inertial");
  const std::vector<double> i = thigh.numbers("diaginertia");
  EXPECT_NEAR(i[0], 0.125 * (3 * 0.019 * 0.019 + 0.104 * 0.104) / 12, 1e-15);
  EXPECT_NEAR(i[1], i[0], 1e-15);
  EXPECT_NEAR(i[2], 0.5 * 0.125 * 0.019 * 0.019, 1e-15);
  EXPECT_EQ(thigh.numbers("pos"), (std::vector<double>{0, 0, -0.052}));
  // Torso: 3.3 kg box 0.34 x 0.11 x 0.09.
  const std::vector<double> t =
      child(named(*root, "body", "torso"), "inertial").numbers("diaginertia");
  EXPECT_NEAR(t[0], 3.3 * (0.11 * 0.11 + 0.09 * 0.09) / 12, 1e-15);
  EXPECT_NEAR(t[1], 3.3 * (0.34 * 0.34 + 0.09 * 0.09) / 12, 1e-15);
  EXPECT_NEAR(t[2], 3.3 * (0.34 * 0.34 + 0.11 * 0.11) / 12, 1e-15);
}

TEST(MjcfExport, HingesAboutYWithTheModelsRanges) {
  const auto root = parse_xml(mjcf_document(test_cat(), WorldSpec{}));
  const std::vector<const Element*> joints = all(*root, "joint");
  std::vector<const Element*> hinges;
  for (const Element* j : joints)
    if (j->has("type") && j->at("type") == "hinge") hinges.push_back(j);
  ASSERT_EQ(hinges.size(), 12u);
  for (const Element* h : hinges) {
    EXPECT_EQ(h->numbers("axis"), (std::vector<double>{0, 1, 0})) << h->at("name");
    EXPECT_EQ(h->at("limited"), "true");
  }
  // test_cat: every range is reference +-60 deg; the knee's reference is 90 deg.
  const std::vector<double> knee = named(*root, "joint", "RH_knee").numbers("range");
  EXPECT_NEAR(knee[0], 30 * M_PI / 180, 1e-15);
  EXPECT_NEAR(knee[1], 150 * M_PI / 180, 1e-15);
  // The shoulder (reference 35) hangs from the torso body, its hinge at the attachment.
  const Element& upper_arm = named(*root, "body", "LF_upper_arm");
  EXPECT_EQ(upper_arm.parent->at("name"), "torso");
  EXPECT_EQ(upper_arm.numbers("pos"), (std::vector<double>{0.125, 0.04, -0.036}));
  EXPECT_NEAR(child(upper_arm, "joint").numbers("range")[0], -25 * M_PI / 180, 1e-15);
  // The forearm's joint sits at the upper arm's distal end, 0.0957 m down its frame.
  const Element& forearm = named(*root, "body", "LF_forearm");
  EXPECT_EQ(forearm.parent, &upper_arm);
  EXPECT_EQ(forearm.numbers("pos"), (std::vector<double>{0, 0, -0.0957}));
}

TEST(MjcfExport, KneeAnkleSpringIsAFixedTendonOnBothJoints) {
  ModelSpec model = test_cat();
  model.knee_ankle.stiffness = 10.0;
  model.knee_ankle.damping = 0.01;
  const auto root = parse_xml(mjcf_document(model, WorldSpec{}));
  const std::vector<const Element*> tendons = all(*root, "fixed");
  ASSERT_EQ(tendons.size(), 2u);
  for (const Element* t : tendons) {
    EXPECT_EQ(t->number("stiffness"), 10.0);
    EXPECT_EQ(t->number("damping"), 0.01);
    EXPECT_NEAR(t->number("springlength"), (90 - 70) * M_PI / 180, 1e-15);  // knee + ankle refs
    ASSERT_EQ(t->children.size(), 2u);
    const std::string leg = t->at("name").substr(0, 2);
    EXPECT_EQ(t->children[0]->at("joint"), leg + "_knee");
    EXPECT_EQ(t->children[1]->at("joint"), leg + "_ankle");
    for (const auto& j : t->children) EXPECT_EQ(j->number("coef"), 1.0);
  }
  model.knee_ankle.enabled = false;
  EXPECT_TRUE(all(*parse_xml(mjcf_document(model, WorldSpec{})), "fixed").empty());
}

TEST(MjcfExport, StartKeyIsTheReferencePostureAtTheStandingHeight) {
  WorldSpec world;
  world.drop_height = 0.005;
  world.start_velocity = {0.3, 0, 0};
  const auto root = parse_xml(mjcf_document(test_cat(), world));
  const Element& key = named(*root, "key", kMjcfStartKey);
  const std::vector<double> qpos = key.numbers("qpos"), qvel = key.numbers("qvel");
  ASSERT_EQ(qpos.size(), 7u + 12u);
  ASSERT_EQ(qvel.size(), 6u + 12u);
  // Hindlimb: 0.104 cos40 + 0.111 cos50 + 0.065 cos20 + 0.009 (foot cap) + 0.02 (hip below the
  // torso centre), the taller of the two girdles (cat_body_test), + the 5 mm drop.
  const double hind = 0.104 * std::cos(deg(40)) + 0.111 * std::cos(deg(50)) +
                      0.065 * std::cos(deg(20)) + 0.009 + 0.02;
  EXPECT_NEAR(qpos[2], hind + 0.005, 1e-12);
  EXPECT_EQ(qpos[3], 1.0);  // level: quaternion w = 1
  EXPECT_NEAR(qpos[7 + 3 * LH + 1], deg(90), 1e-15);
  EXPECT_NEAR(qpos[7 + 3 * RF + 2], deg(-15), 1e-15);
  EXPECT_EQ(qvel[0], 0.3);
}

TEST(MjcfExport, SplayRollsEachLegOutward) {
  ModelSpec model = test_cat();
  for (LegSpec& leg : model.legs) leg.splay = deg(12);
  const auto root = parse_xml(mjcf_document(model, WorldSpec{}));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::vector<double> aa =
        named(*root, "body", mjcf_body_name(leg, 0)).numbers("axisangle");
    ASSERT_EQ(aa.size(), 4u);
    EXPECT_EQ((std::vector<double>{aa[0], aa[1], aa[2]}), (std::vector<double>{1, 0, 0}));
    // A roll by a about x takes the hanging leg (0, 0, -1) to (0, sin a, -cos a): its y must
    // point away from the body, the side of the attachment.
    EXPECT_GT(std::sin(aa[3]) * model.legs[leg].attachment[1], 0.0) << kLegNames[leg];
    EXPECT_NEAR(std::abs(aa[3]), deg(12), 1e-15);
  }
}

TEST(MjcfExport, FootPadOnlyWhereItStandsOutOfTheFootCapsule) {
  ModelSpec model = test_cat();  // pad 0.008 inside the 0.009 foot capsule: no pad geom
  EXPECT_THROW(named(*parse_xml(mjcf_document(model, WorldSpec{})), "geom", "LH_foot_pad"),
               std::runtime_error);
  model.legs[LH].foot_radius = 0.012;  // wider than the capsule: a sphere at the toe
  const auto sphere = parse_xml(mjcf_document(model, WorldSpec{}));
  const Element& pad = named(*sphere, "geom", "LH_foot_pad");
  EXPECT_EQ(pad.at("type"), "sphere");
  EXPECT_EQ(pad.number("size"), 0.012);
  EXPECT_EQ(pad.numbers("pos"), (std::vector<double>{0, 0, -0.065}));
  model.legs[LH].foot_radius = 0.008;
  model.legs[LH].foot_width = 0.03;  // a capsule across the leg, 3 cm overall
  const auto wide = parse_xml(mjcf_document(model, WorldSpec{}));
  const std::vector<double> ends = named(*wide, "geom", "LH_foot_pad").numbers("fromto");
  const double length = std::hypot(ends[3] - ends[0], ends[4] - ends[1], ends[5] - ends[2]);
  EXPECT_NEAR(length + 2 * 0.008, 0.03, 1e-15);
  EXPECT_NEAR(ends[4], -ends[1], 1e-15);  // across the leg (along y), centred on the toe
  EXPECT_NEAR(0.5 * (ends[2] + ends[5]), -0.065, 1e-15);
}

TEST(MjcfExport, WorldOptionsAndGroundFriction) {
  WorldSpec world;
  world.timestep = 0.0005;
  world.gravity = 9.0;
  world.friction = 0.7;
  const auto root = parse_xml(mjcf_document(test_cat(), world));
  const Element& option = *all(*root, "option").at(0);
  EXPECT_EQ(option.number("timestep"), 0.0005);
  EXPECT_EQ(option.numbers("gravity"), (std::vector<double>{0, 0, -9.0}));
  const Element& ground = named(*root, "geom", "ground");
  EXPECT_EQ(ground.number("friction"), 0.7);
  EXPECT_EQ(named(*root, "geom", "LH_shank").number("friction"), 0.7);
  // The cat collides with the ground only: no cat geom accepts contacts from another cat geom.
  for (const Element* g : all(*root, "geom")) {
    if (g == &ground) continue;
    EXPECT_EQ(g->at("conaffinity"), "0") << g->at("name");
  }
}

}  // namespace
}  // namespace felis::body
