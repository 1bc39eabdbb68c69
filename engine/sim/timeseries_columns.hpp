// The column schema of timeseries.csv (Recording::columns()): every column name is built here,
// and the recorder, the plots (render/) and the figures look columns up through these functions
// instead of spelling names out. Header-only (std and engine/common only), so render/ may use it
// without linking the simulation.
//   t, torso_{x,y,z,vx,vy,vz,ax,az,pitch,roll,yaw}          the torso
//   <leg>_{grf,stance}                                      per leg (LF RF LH RH)
//   <leg>_<joint>_{angle,velocity,torque,passive_torque}    per joint (shoulder ... ankle)
//   <leg>_foot_{x,z}                                        per foot
//   then the controller's channels, e.g. <leg>_{rg,pf1,pf2,swing_law} (ReflexCpgController).
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include "engine/common/legs.hpp"

namespace felis::sim::columns {

inline const std::string kTime = "t";

/// "LF_stance" for leg 0 and "stance".
inline std::string leg_column(int leg, const std::string& quantity) {
  return std::string(kLegNames[leg]) + "_" + quantity;
}

/// "LF_shoulder_torque" for leg 0, joint 0 and "torque".
inline std::string joint_column(int leg, int k, const std::string& quantity) {
  return leg_column(leg, std::string(joint_name(leg, k)) + "_" + quantity);
}

/// leg_column() of every leg (in leg order) for each quantity in turn, per leg:
/// per_leg({"pf1", "pf2"}) = LF_pf1, LF_pf2, RF_pf1, ...
inline std::vector<std::string> per_leg(std::initializer_list<const char*> quantities) {
  std::vector<std::string> names;
  for (int leg = 0; leg < kLegCount; ++leg)
    for (const char* quantity : quantities) names.push_back(leg_column(leg, quantity));
  return names;
}

/// joint_column() of the joints of `legs` (in leg order, then joint order).
inline std::vector<std::string> per_joint(const std::string& quantity,
                                          std::initializer_list<int> legs = {0, 1, 2, 3}) {
  std::vector<std::string> names;
  for (int leg : legs)
    for (int k = 0; k < kJointsPerLeg; ++k) names.push_back(joint_column(leg, k, quantity));
  return names;
}

/// The torso's columns: position, velocity, acceleration (mean over the recording interval) and
/// attitude.
inline std::vector<std::string> torso_columns() {
  return {"torso_x",  "torso_y",  "torso_z",     "torso_vx",   "torso_vy", "torso_vz",
          "torso_ax", "torso_az", "torso_pitch", "torso_roll", "torso_yaw"};
}

/// The columns every episode records, before the controller's channels.
inline std::vector<std::string> body_columns() {
  std::vector<std::string> c{kTime};
  for (const std::string& name : torso_columns()) c.push_back(name);
  for (int leg = 0; leg < kLegCount; ++leg) {
    c.push_back(leg_column(leg, "grf"));
    c.push_back(leg_column(leg, "stance"));
  }
  for (int leg = 0; leg < kLegCount; ++leg)
    for (int k = 0; k < kJointsPerLeg; ++k)
      for (const char* quantity : {"angle", "velocity", "torque", "passive_torque"})
        c.push_back(joint_column(leg, k, quantity));
  for (int leg = 0; leg < kLegCount; ++leg) {
    c.push_back(leg_column(leg, "foot_x"));
    c.push_back(leg_column(leg, "foot_z"));
  }
  return c;
}

}  // namespace felis::sim::columns
