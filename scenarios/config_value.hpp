// `felis validate FILE --get dotted.key`: the value a configuration file gives a key, after its
// `base:` chain and the `--set` overrides, so scripts read values without parsing YAML themselves.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace felis::scenarios {

/// The value at `key` (`torso.mass`, `terrain.friction`) of `file`: a scalar's text, or a mapping
/// or sequence in YAML flow style. In a scenario, `model.<path>` reads the model file it names (as
/// `--set model.<path>=...` edits it). Throws config::ConfigError (file:line:col) when a key on the
/// way is missing or is no mapping.
std::string config_value(const std::filesystem::path& file,
                         const std::vector<std::string>& overrides, const std::string& key);

}  // namespace felis::scenarios
