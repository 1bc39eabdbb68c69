#include "engine/reflex/muscle_layout.hpp"

#include <stdexcept>

namespace felis::reflex {

std::string flat_muscle_label(int flat_index) {
  if (flat_index < 0 || flat_index >= kNumMuscles) {
    throw std::out_of_range("flat_muscle_label: index " + std::to_string(flat_index));
  }
  for (int leg = kNumLegs - 1; leg >= 0; --leg) {
    if (flat_index >= first_muscle(leg)) {
      return std::string(kLegNames[leg]) + "_" + muscle_name(leg, flat_index - first_muscle(leg));
    }
  }
  return {};  // unreachable
}

}  // namespace felis::reflex
