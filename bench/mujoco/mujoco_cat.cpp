#include "bench/mujoco/mujoco_cat.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "engine/body/mjcf_export.hpp"
#include "engine/body/passive_torques.hpp"

namespace felis::mujoco {
namespace {

// The exported document's layout: a free joint (qpos 7, qvel 6), then the 12 hinges in felis's
// joint order (mjcf_export.cpp writes the legs LF, RF, LH, RH, each proximal to distal).
constexpr int kFreeQpos = 7;
constexpr int kFreeQvel = 6;

}  // namespace

MujocoModel::MujocoModel(const body::ModelSpec& model, const body::WorldSpec& world, bool pyramidal)
    : spec_(model), limits_only_(model), document_(body::mjcf_document(model, world)) {
  limits_only_.knee_ankle.enabled = false;
  // Loaded from memory: a virtual file system holding the one document (mjVFS is ~2 MB: heap).
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "felis_cat.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(document_.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot make the in-memory model file");
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], document_.data(), document_.size());
  char error[1024] = "";
  model_ = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (model_ == nullptr) throw std::runtime_error(std::string("MuJoCo: ") + error);
  if (model_->nq != kFreeQpos + body::kNumJoints || model_->nv != kFreeQvel + body::kNumJoints ||
      model_->nu != body::kNumJoints || model_->nkey < 1) {
    mj_deleteModel(model_);
    throw std::runtime_error("MuJoCo: the exported cat has an unexpected layout");
  }
  // felis's soft limits replace MuJoCo's limit constraint (MujocoCat::step).
  model_->opt.disableflags |= mjDSBL_LIMIT;
  if (pyramidal) model_->opt.cone = mjCONE_PYRAMIDAL;
}

MujocoModel::~MujocoModel() { mj_deleteModel(model_); }

MujocoCat::MujocoCat(const MujocoModel& model, double max_joint_velocity)
    : model_(model), max_joint_velocity_(max_joint_velocity) {
  data_ = mj_makeData(model_.get());
  if (data_ == nullptr) throw std::runtime_error("MuJoCo: mj_makeData failed");
  const int key = mj_name2id(model_.get(), mjOBJ_KEY, body::kMjcfStartKey);
  mj_resetDataKeyframe(model_.get(), data_, key);
  mj_forward(model_.get(), data_);
}

MujocoCat::~MujocoCat() { mj_deleteData(data_); }

void MujocoCat::set_joint_torques(const std::array<double, body::kNumJoints>& torques) {
  for (int j = 0; j < body::kNumJoints; ++j) data_->ctrl[j] = torques[j];
}

void MujocoCat::step() {
  // The soft limits only: the knee–ankle spring is the model's tendon (MuJoCo adds it).
  const auto passive =
      body::passive_joint_torques(model_.limits_only(), joint_angles(), joint_velocities());
  for (int j = 0; j < body::kNumJoints; ++j) data_->qfrc_applied[kFreeQvel + j] = passive[j];
  const mjModel* m = model_.get();
  mj_forward(m, data_);
  if (max_joint_velocity_ > 0.0) {
    // The Euler step sets qvel += dt qacc (no joint damping in the model): limit the new velocity
    // by limiting qacc, as Bullet clamps its velocities before stepping the positions.
    const double dt = m->opt.timestep;
    for (int j = kFreeQvel; j < kFreeQvel + body::kNumJoints; ++j) {
      const double v = data_->qvel[j] + dt * data_->qacc[j];
      const double clamped = std::clamp(v, -max_joint_velocity_, max_joint_velocity_);
      if (clamped != v) data_->qacc[j] = (clamped - data_->qvel[j]) / dt;
    }
  }
  mj_Euler(m, data_);
}

double MujocoCat::time() const { return data_->time; }

body::Vec3 MujocoCat::torso_position() const {
  return {data_->qpos[0], data_->qpos[1], data_->qpos[2]};
}

double MujocoCat::torso_pitch() const {
  // xmat of the torso body (id 1): row-major, body to world, as Bullet's basis.
  const mjtNum* r = data_->xmat + 9 * 1;
  return std::asin(-r[6]);
}

double MujocoCat::torso_roll() const {
  const mjtNum* r = data_->xmat + 9 * 1;
  return std::atan2(r[7], r[8]);
}

std::array<double, body::kNumJoints> MujocoCat::joint_angles() const {
  std::array<double, body::kNumJoints> q{};
  for (int j = 0; j < body::kNumJoints; ++j) q[j] = data_->qpos[kFreeQpos + j];
  return q;
}

std::array<double, body::kNumJoints> MujocoCat::joint_velocities() const {
  std::array<double, body::kNumJoints> v{};
  for (int j = 0; j < body::kNumJoints; ++j) v[j] = data_->qvel[kFreeQvel + j];
  return v;
}

int MujocoCat::contacts() const { return data_->ncon; }

double MujocoCat::deepest_penetration() const {
  double deepest = 0.0;
  for (int c = 0; c < data_->ncon; ++c) deepest = std::max(deepest, -data_->contact[c].dist);
  return deepest;
}

}  // namespace felis::mujoco
