// The `muscles` block of a model file -> muscle::MuscleSetSpec (20 muscles, legs LF RF LH RH).
#pragma once

#include <filesystem>
#include <optional>

#include "engine/muscle/mtu.hpp"
#include "engine/muscle/muscle_set.hpp"
#include "scenarios/config/map_reader.hpp"

namespace felis::scenarios {

// Reads `muscles.forelimb.{SF,SE,EF,EE,WF,WE}` and `muscles.hindlimb.{IP,BFA,BFP,VA}`, mirrored to
// both sides. Returns nothing when the file has no `muscles` block.
std::optional<muscle::MuscleSetSpec> load_muscles(const std::filesystem::path& model_file);
/// The same from a model file's top level already read (marks `muscles` read).
std::optional<muscle::MuscleSetSpec> read_muscles(config::MapReader& root);

// One muscle's mechanics `{f_max, l_opt, l_slack, v_max, tau_act, tau_deact}` (also the bench's
// `muscle:` map).
muscle::MuscleParams read_muscle_params(config::MapReader& m);

}  // namespace felis::scenarios
