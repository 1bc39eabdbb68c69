// The configuration layer in one include: Document (parsing), MapReader (checked reading),
// apply_overrides (--set), ConfigError (file:line:col errors).
//
//   felis::config::Document document = felis::config::Document::load("configs/walk.yaml");
//   felis::config::apply_overrides(document, {"duration=20"});
//   felis::config::MapReader scenario = document.root();
//   const double duration = scenario.number_in("duration", 10.0, felis::config::Range::above(0));
//   const std::filesystem::path model = scenario.path("model");
//   scenario.finish();  // unknown keys are errors
#pragma once

#include "scenarios/config/config_error.hpp"
#include "scenarios/config/document.hpp"
#include "scenarios/config/map_reader.hpp"
#include "scenarios/config/overrides.hpp"
