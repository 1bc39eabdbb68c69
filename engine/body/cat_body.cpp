#include "engine/body/cat_body.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/body/passive_torques.hpp"

namespace felis::body {
namespace {

// Collision groups: the animal collides with the ground only (no self-collision: the legs are
// sagittal and the paper's model has none).
constexpr int kBodyGroup = 1 << 6;
constexpr int kGroundGroup = 1 << 7;
// A manifold point counts as touching when closer than this (m).
constexpr double kTouchDistance = 1e-3;

btVector3 to_bt(const Vec3& v) { return btVector3(v[0], v[1], v[2]); }
Vec3 from_bt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

// The pad lies across the leg when it is wider than its sphere (LegSpec::foot_width).
bool wide_pad(const LegSpec& leg) { return leg.foot_width > 2.0 * leg.foot_radius; }

// Orientation of a wide pad in its segment's frame: the capsule's z axis along the torso's y axis,
// which the splay tilts by -side x splay about x in the leg's frame. On a splayed leg the foot's
// pitch then turns the pad about the vertical by about sin(splay) sin(pitch) (4 degrees at the
// reference posture) and tilts it by well under a degree: the pad stays level.
btQuaternion pad_rotation(const LegSpec& leg) {
  return btQuaternion(btVector3(1, 0, 0), -0.5 * SIMD_PI - leg_side(leg) * leg.splay);
}

// Distance between the end-cap centres of a wide pad's capsule.
double pad_length(const LegSpec& leg) { return leg.foot_width - 2.0 * leg.foot_radius; }

// Solid cylinder of the capsule's length and radius: a close, simple inertia for a limb segment.
btVector3 segment_inertia(const SegmentSpec& s) {
  const double transverse = s.mass * (3.0 * s.radius * s.radius + s.length * s.length) / 12.0;
  const double axial = 0.5 * s.mass * s.radius * s.radius;
  return btVector3(transverse, transverse, axial);
}

btVector3 box_inertia(double mass, const Vec3& size) {
  return btVector3(mass * (size[1] * size[1] + size[2] * size[2]) / 12.0,
                   mass * (size[0] * size[0] + size[2] * size[2]) / 12.0,
                   mass * (size[0] * size[0] + size[1] * size[1]) / 12.0);
}

void validate(const ModelSpec& model, const WorldSpec& world) {
  if (!(model.torso.mass > 0.0)) throw std::invalid_argument("torso mass must be > 0");
  for (const LegSpec& leg : model.legs)
    for (const SegmentSpec& s : leg.segments)
      if (!(s.mass > 0.0) || !(s.length > 0.0) || !(s.radius > 0.0))
        throw std::invalid_argument("segment " + leg.name + "." + s.name +
                                    ": mass, length and radius must be > 0");
  if (!(world.timestep > 0.0)) throw std::invalid_argument("timestep must be > 0");
}

// The ground plane, with a broadphase box that is the half-space below it (flat ground only).
// btStaticPlaneShape reports an infinite box, so every collider (torso, thighs, ...) is paired with
// the ground and goes through the narrowphase every step, however high it is. Bullet makes contact
// points only closer than the breaking threshold, and every collider box is conservative and grown
// by that threshold, so the pairs dropped here are exactly those that could have no contact point:
// the contacts are the same, only cheaper to find (docs/performance.md).
class FlatGroundShape : public btStaticPlaneShape {
 public:
  FlatGroundShape() : btStaticPlaneShape(btVector3(0, 0, 1), 0.0) {}
  void getAabb(const btTransform& t, btVector3& aabb_min, btVector3& aabb_max) const override {
    btStaticPlaneShape::getAabb(t, aabb_min, aabb_max);
    aabb_max.setZ(t.getOrigin().z() + getPlaneConstant());
  }
};

}  // namespace

struct CatBody::Impl {
  ModelSpec model;
  WorldSpec world;
  double reference_height = 0.0;

  // Bullet objects, destroyed in reverse order of creation.
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld dynamics{&dispatcher, &broadphase, &solver, &collision_config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::unique_ptr<btRigidBody> ground;
  std::unique_ptr<btMultiBody> multibody;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  // [0] torso, then links

  std::array<double, kNumJoints> actuator_torque{};
  std::array<double, kNumJoints> passive_torque{};
  Sensors sensors;

  Impl(const ModelSpec& m, const WorldSpec& w) : model(m), world(w) {
    validate(model, world);
    reference_height = standing_torso_height(model);
    dynamics.setGravity(btVector3(0, 0, -world.gravity));
    dynamics.getSolverInfo().m_numIterations = world.solver_iterations;
    dynamics.getSolverInfo().m_leastSquaresResidualThreshold =
        static_cast<btScalar>(world.solver_residual_threshold);
    build_ground();
    build_cat();
    refresh_sensors();
  }

  ~Impl() {
    for (auto& c : colliders) dynamics.removeCollisionObject(c.get());
    if (multibody) dynamics.removeMultiBody(multibody.get());
    if (ground) dynamics.removeRigidBody(ground.get());
  }

  btCollisionShape* keep(btCollisionShape* shape) {
    shapes.emplace_back(shape);
    return shape;
  }

  void build_ground() {
    const btVector3 normal(-std::sin(world.slope), 0.0, std::cos(world.slope));
    // A sloped plane's half-space is unbounded in z: it keeps Bullet's infinite box.
    btCollisionShape* plane =
        keep(world.slope == 0.0 ? static_cast<btCollisionShape*>(new FlatGroundShape())
                                : new btStaticPlaneShape(normal, 0.0));
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, plane);
    ground = std::make_unique<btRigidBody>(info);
    ground->setFriction(world.friction);
    ground->setRestitution(0.0);
    dynamics.addRigidBody(ground.get(), kGroundGroup, kBodyGroup);
    // The ground never moves: its box is computed once, not every step. The animal's colliders
    // are active (the multibody cannot sleep), so theirs are still updated every step.
    dynamics.setForceUpdateAllAabbs(false);
  }

  void build_cat() {
    const int num_links = kNumJoints;
    const TorsoSpec& torso = model.torso;
    multibody =
        std::make_unique<btMultiBody>(num_links, torso.mass, box_inertia(torso.mass, torso.size),
                                      /*fixedBase=*/false, /*canSleep=*/false);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const LegSpec& spec = model.legs[leg];
      for (int k = 0; k < kJointsPerLeg; ++k) {
        const int link = kJointsPerLeg * leg + k;
        const SegmentSpec& seg = spec.segments[k];
        const int parent = k == 0 ? -1 : link - 1;
        const btVector3 parent_com_to_pivot =
            k == 0 ? to_bt(spec.attachment) : btVector3(0, 0, -0.5 * spec.segments[k - 1].length);
        // The first segment carries the splay (a fixed roll of the leg's frame); the distal
        // segments inherit it, so every hinge axis of the leg is tilted the same way.
        const btQuaternion parent_to_this =
            k == 0 ? btQuaternion(btVector3(1, 0, 0), -leg_side(spec) * spec.splay)
                   : btQuaternion::getIdentity();
        multibody->setupRevolute(link, seg.mass, segment_inertia(seg), parent, parent_to_this,
                                 btVector3(0, 1, 0), parent_com_to_pivot,
                                 btVector3(0, 0, -0.5 * seg.length),
                                 /*disableParentCollision=*/true);
        multibody->setJointPos(link, spec.joints[k].reference);
      }
    }
    multibody->finalizeMultiDof();
    // No hidden damping (Bullet's default is 0.04): what damps the cat is in the model.
    multibody->setLinearDamping(world.linear_damping);
    multibody->setAngularDamping(world.angular_damping);
    multibody->setCanSleep(false);
    multibody->setHasSelfCollision(false);
    multibody->setUseGyroTerm(true);

    // Torso level, feet of the reference posture just touching the (flat) ground.
    btTransform base;
    base.setIdentity();
    base.setOrigin(btVector3(0, 0, reference_height + world.drop_height));
    multibody->setBaseWorldTransform(base);
    multibody->setBaseVel(to_bt(world.start_velocity));
    dynamics.addMultiBody(multibody.get(), kBodyGroup, kGroundGroup);

    add_collider(-1, keep(new btBoxShape(0.5 * to_bt(torso.size))));
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const LegSpec& spec = model.legs[leg];
      for (int k = 0; k < kJointsPerLeg; ++k) {
        const SegmentSpec& seg = spec.segments[k];
        btCollisionShape* capsule = keep(new btCapsuleShapeZ(seg.radius, seg.length));
        // The foot is the segment's capsule plus a pad sphere centred on its distal end. A pad no
        // wider than the capsule lies inside the capsule's end cap, so the union is the capsule
        // itself: then the capsule alone is the collider (the same surface, one contact manifold
        // instead of a compound's two; docs/performance.md).
        const bool pad_inside_capsule = spec.foot_radius <= seg.radius && !wide_pad(spec);
        if (k < kJointsPerLeg - 1 || pad_inside_capsule) {
          add_collider(kJointsPerLeg * leg + k, capsule);
          continue;
        }
        auto* foot = new btCompoundShape(/*enableDynamicAabbTree=*/false, 2);
        keep(foot);
        btTransform t;
        t.setIdentity();
        foot->addChildShape(t, capsule);
        t.setOrigin(btVector3(0, 0, -0.5 * seg.length));
        if (wide_pad(spec)) {
          t.setRotation(pad_rotation(spec));
          foot->addChildShape(t, keep(new btCapsuleShapeZ(spec.foot_radius, pad_length(spec))));
        } else {
          foot->addChildShape(t, keep(new btSphereShape(spec.foot_radius)));
        }
        add_collider(kJointsPerLeg * leg + k, foot);
      }
    }
    btAlignedObjectArray<btQuaternion> world_to_local;
    btAlignedObjectArray<btVector3> local_origin;
    multibody->forwardKinematics(world_to_local, local_origin);
    multibody->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
  }

  void add_collider(int link, btCollisionShape* shape) {
    auto collider = std::make_unique<btMultiBodyLinkCollider>(multibody.get(), link);
    collider->setCollisionShape(shape);
    collider->setFriction(1.0);  // combined friction = product: the ground's value rules
    collider->setRestitution(0.0);
    dynamics.addCollisionObject(collider.get(), kBodyGroup, kGroundGroup);
    if (link < 0)
      multibody->setBaseCollider(collider.get());
    else
      multibody->getLink(link).m_collider = collider.get();
    colliders.push_back(std::move(collider));
  }

  void apply_torques() {
    passive_torque = passive_joint_torques(model, sensors.joint_angle, sensors.joint_velocity);
    for (int j = 0; j < kNumJoints; ++j)
      multibody->addJointTorque(j, actuator_torque[j] + passive_torque[j]);
  }

  void step() {
    apply_torques();
    // One real step of dt (the default arguments would step at a fixed 60 Hz and interpolate).
    dynamics.stepSimulation(world.timestep, 0, world.timestep);
    sensors.time += world.timestep;
    refresh_sensors();
  }

  void refresh_sensors() {
    for (int j = 0; j < kNumJoints; ++j) {
      sensors.joint_angle[j] = multibody->getJointPos(j);
      sensors.joint_velocity[j] = multibody->getJointVel(j);
    }
    const btTransform base = multibody->getBaseWorldTransform();
    sensors.torso_position = from_bt(base.getOrigin());
    sensors.torso_velocity = from_bt(multibody->getBaseVel());
    btScalar yaw, pitch, roll;
    base.getBasis().getEulerYPR(yaw, pitch, roll);
    sensors.torso_roll = roll;
    sensors.torso_pitch = pitch;
    sensors.torso_yaw = yaw;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int foot = kJointsPerLeg * leg + kJointsPerLeg - 1;
      const double length = model.legs[leg].segments[kJointsPerLeg - 1].length;
      const btTransform& t = multibody->getLink(foot).m_collider->getWorldTransform();
      sensors.foot_position[leg] = from_bt(t * btVector3(0, 0, -0.5 * length));
    }
    read_contacts();
  }

  // Normal ground force per foot from the contact manifolds: the solver's normal impulse / dt.
  void read_contacts() {
    sensors.foot_force.fill(0.0);
    sensors.non_foot_contact = false;
    const int manifolds = dispatcher.getNumManifolds();
    for (int m = 0; m < manifolds; ++m) {
      const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      if (manifold->getNumContacts() == 0) continue;
      const btCollisionObject* a = manifold->getBody0();
      const btCollisionObject* b = manifold->getBody1();
      const btCollisionObject* other = a == ground.get() ? b : (b == ground.get() ? a : nullptr);
      if (other == nullptr) continue;
      const btMultiBodyLinkCollider* collider = btMultiBodyLinkCollider::upcast(other);
      if (collider == nullptr) continue;
      const int link = collider->m_link;
      const bool is_foot = link >= 0 && link % kJointsPerLeg == kJointsPerLeg - 1;
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        const btManifoldPoint& point = manifold->getContactPoint(p);
        if (point.getDistance() > kTouchDistance) continue;
        if (is_foot)
          sensors.foot_force[link / kJointsPerLeg] += point.m_appliedImpulse / world.timestep;
        else
          sensors.non_foot_contact = true;
      }
    }
  }

  BodyState state() const {
    BodyState out;
    out.shapes.reserve(1 + kNumJoints + kNumLegs);  // torso, segments, foot pads
    out.time = sensors.time;
    out.torso_position = sensors.torso_position;
    out.ground_normal = {-std::sin(world.slope), 0.0, std::cos(world.slope)};
    auto pose = [](const btTransform& t, ShapeKind kind, const Vec3& size, PartId part) {
      ShapePose s;
      s.kind = kind;
      s.size = size;
      s.position = from_bt(t.getOrigin());
      const btQuaternion q = t.getRotation();
      s.orientation = {q.x(), q.y(), q.z(), q.w()};
      s.part = part;
      return s;
    };
    out.shapes.push_back(pose(multibody->getBaseWorldTransform(), ShapeKind::box, model.torso.size,
                              PartId::torso()));
    for (int leg = 0; leg < kNumLegs; ++leg)
      for (int k = 0; k < kJointsPerLeg; ++k) {
        const int link = kJointsPerLeg * leg + k;
        const SegmentSpec& seg = model.legs[leg].segments[k];
        const btTransform& t = multibody->getLink(link).m_collider->getWorldTransform();
        out.shapes.push_back(
            pose(t, ShapeKind::capsule, {seg.radius, seg.length, 0}, PartId::segment(leg, k)));
        if (k == kJointsPerLeg - 1) {
          const LegSpec& spec = model.legs[leg];
          btTransform pad = t;
          pad.setOrigin(t * btVector3(0, 0, -0.5 * seg.length));
          if (wide_pad(spec)) {
            pad.setRotation(t.getRotation() * pad_rotation(spec));
            out.shapes.push_back(pose(pad, ShapeKind::capsule,
                                      {spec.foot_radius, pad_length(spec), 0}, PartId::foot(leg)));
          } else {
            out.shapes.push_back(
                pose(pad, ShapeKind::sphere, {spec.foot_radius, 0, 0}, PartId::foot(leg)));
          }
        }
      }
    return out;
  }
};

CatBody::CatBody(const ModelSpec& model, const WorldSpec& world)
    : impl_(std::make_unique<Impl>(model, world)) {}
CatBody::~CatBody() = default;

void CatBody::set_joint_torques(const std::array<double, kNumJoints>& torques) {
  impl_->actuator_torque = torques;
}
void CatBody::add_external_force(int part, const Vec3& force) {
  const btVector3 f(force[0], force[1], force[2]);
  if (part == 0)
    impl_->multibody->addBaseForce(f);
  else
    impl_->multibody->addLinkForce(part - 1, f);
}
void CatBody::step() { impl_->step(); }
const Sensors& CatBody::sensors() const { return impl_->sensors; }
const std::array<double, kNumJoints>& CatBody::passive_torques() const {
  return impl_->passive_torque;
}
BodyState CatBody::state() const { return impl_->state(); }
const ModelSpec& CatBody::model() const { return impl_->model; }
const WorldSpec& CatBody::world() const { return impl_->world; }
double CatBody::reference_torso_height() const { return impl_->reference_height; }
double CatBody::total_mass() const { return impl_->model.total_mass(); }

}  // namespace felis::body
