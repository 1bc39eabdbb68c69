// A small cat model built in code for the body tests (the YAML model is tested in scenarios/).
#pragma once

#include <cmath>

#include "engine/body/model_spec.hpp"

namespace felis::body::testing {

inline double deg(double d) { return d * M_PI / 180.0; }

inline ModelSpec test_cat() {
  ModelSpec m;
  m.torso.size = {0.34, 0.11, 0.09};
  m.torso.mass = 3.3;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegSpec& l = m.legs[leg];
    l.name = kLegNames[leg];
    l.forelimb = is_forelimb(leg);
    const double side = (leg == LF || leg == LH) ? 1.0 : -1.0;
    if (l.forelimb) {
      l.attachment = {0.125, side * 0.04, -0.036};
      l.segments = {SegmentSpec{"upper_arm", 0.0957, 0.017, 0.092},
                    SegmentSpec{"forearm", 0.0848, 0.012, 0.043},
                    SegmentSpec{"paw", 0.035, 0.009, 0.0094}};
      const double ref[3] = {35, -40, -15};
      for (int k = 0; k < 3; ++k) {
        l.joints[k].name = kForelimbJointNames[k];
        l.joints[k].reference = deg(ref[k]);
        l.joints[k].lower = deg(ref[k] - 60);
        l.joints[k].upper = deg(ref[k] + 60);
      }
    } else {
      l.attachment = {-0.125, side * 0.045, -0.02};
      l.segments = {SegmentSpec{"thigh", 0.104, 0.019, 0.125},
                    SegmentSpec{"shank", 0.111, 0.013, 0.062},
                    SegmentSpec{"foot", 0.065, 0.009, 0.0175}};
      const double ref[3] = {-40, 90, -70};
      for (int k = 0; k < 3; ++k) {
        l.joints[k].name = kHindlimbJointNames[k];
        l.joints[k].reference = deg(ref[k]);
        l.joints[k].lower = deg(ref[k] - 60);
        l.joints[k].upper = deg(ref[k] + 60);
      }
    }
    l.foot_radius = 0.008;
  }
  m.knee_ankle.q_ref = deg(90 - 70);
  return m;
}

}  // namespace felis::body::testing
