#include "engine/reflex/controller_params.hpp"

#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>

namespace felis::reflex {

namespace {

// The list's entries (controller_parameters.def) as ParameterSpec rows. The name of each is the
// field's own spelling and the value text the default's own digits, so none can drift apart.
// clang-format off
#define FELIS_SPEC(name, value, free, lower, upper, lower_text, upper_text, printed, primary,      \
                   primary_field, origin, doc, note)                                               \
  ParameterSpec{#name, &ControllerParams::name, value, #value, free, lower, upper, lower_text,     \
                upper_text, printed, primary, primary_field, origin, doc, note},
#define FELIS_TABLE_I(name, value, lower, upper, doc, note)                                        \
  FELIS_SPEC(name, value, true, lower, upper, #lower, #upper, true, nullptr, nullptr,              \
             Origin::paper, doc, note)
#define FELIS_FREE(name, value, lower, upper, doc, note)                                           \
  FELIS_SPEC(name, value, true, lower, upper, #lower, #upper, false, nullptr, nullptr,             \
             Origin::paper, doc, note)
#define FELIS_TIED(name, primary, value, doc, note)                                                \
  FELIS_SPEC(name, value, false, 0.0, 0.0, nullptr, nullptr, false, #primary,                      \
             &ControllerParams::primary, Origin::paper, doc, note)
#define FELIS_UNPRINTED(name, value, doc, note)                                                    \
  FELIS_SPEC(name, value, false, 0.0, 0.0, nullptr, nullptr, false, nullptr, nullptr,              \
             Origin::paper, doc, note)
#define FELIS_OURS(name, value, doc, note)                                                         \
  FELIS_SPEC(name, value, false, 0.0, 0.0, nullptr, nullptr, false, nullptr, nullptr,              \
             Origin::ours, doc, note)
// clang-format on
const ParameterSpec kParameterSpecs[] = {
#include "engine/reflex/controller_parameters.def"
};
#undef FELIS_SPEC

// The spelling of each choice of each option enum (controller_options.def), in enum order.
template <class Enum>
struct ChoiceName {
  const char* name;
  Enum value;
};
template <class Enum>
struct EnumChoices;
// clang-format off
#define FELIS_ENUM(Type)                                                                           \
  template <>                                                                                      \
  struct EnumChoices<Type> {                                                                       \
    using E = Type;                                                                                \
    static constexpr ChoiceName<E> list[] = {
#define FELIS_CHOICE(name) {#name, E::name},
#define FELIS_END_ENUM }; };
// clang-format on
#include "engine/reflex/controller_options.def"

// An option bound to `field`: its choices with `fallback` (the default) first, then the others in
// enum order.
template <class Enum>
NamedOption make_option(const char* name, Enum* field, Enum fallback, Origin origin,
                        const char* doc) {
  std::vector<std::pair<std::string, Enum>> choices;
  for (const auto& c : EnumChoices<Enum>::list)
    if (c.value == fallback) choices.emplace_back(c.name, c.value);
  for (const auto& c : EnumChoices<Enum>::list)
    if (c.value != fallback) choices.emplace_back(c.name, c.value);
  NamedOption option;
  option.name = name;
  option.doc = doc;
  option.origin = origin;
  for (const auto& choice : choices) option.choices.push_back(choice.first);
  option.get = [field, choices]() {
    for (const auto& choice : choices) {
      if (choice.second == *field) return choice.first;
    }
    return std::string("?");
  };
  option.set = [field, choices](const std::string& value) {
    for (const auto& choice : choices) {
      if (choice.first == value) {
        *field = choice.second;
        return true;
      }
    }
    return false;
  };
  return option;
}

}  // namespace

const std::vector<ParameterSpec>& controller_parameter_specs() {
  static const std::vector<ParameterSpec> specs(std::begin(kParameterSpecs),
                                                std::end(kParameterSpecs));
  return specs;
}

std::vector<NamedParameter> controller_parameter_table(ControllerParams& params) {
  std::vector<NamedParameter> table;
  for (const ParameterSpec& spec : controller_parameter_specs())
    table.push_back(NamedParameter{spec.name, &(params.*spec.field), spec.doc});
  return table;
}

std::vector<NamedOption> controller_option_table(ControllerParams& params) {
  InterpretationOptions& o = params.options;
  return {
#define FELIS_OPTION(field, Type, default_choice, origin, note) \
  make_option(#field, &o.field, Type::default_choice, Origin::origin, note),
#include "engine/reflex/controller_options.def"
  };
}

const std::vector<SharedRow>& shared_table_rows() {
  static const std::vector<SharedRow> rows = [] {
    std::vector<SharedRow> out;
    for (const ParameterSpec& spec : controller_parameter_specs())
      if (spec.primary != nullptr) out.push_back(SharedRow{spec.primary, spec.name});
    return out;
  }();
  return rows;
}

ControllerParams resolve_shared_rows(const ControllerParams& params) {
  ControllerParams resolved = params;
  if (params.options.shared_table_rows != SharedTableRows::tied) return resolved;
  for (const ParameterSpec& spec : controller_parameter_specs())
    if (spec.primary_field != nullptr) resolved.*spec.field = resolved.*spec.primary_field;
  return resolved;
}

void validate(const ControllerParams& params) {
  ControllerParams copy = params;
  for (const auto& entry : controller_parameter_table(copy)) {
    if (!std::isfinite(*entry.value)) {
      throw std::invalid_argument("controller parameter " + entry.name + " is not finite");
    }
  }
  if (!(params.stance_F_off < params.stance_F_on)) {
    throw std::invalid_argument("stance_F_off must be below stance_F_on (hysteresis)");
  }
  if (params.stance_F_off < 0.0) {
    throw std::invalid_argument("stance_F_off must not be negative");
  }
  if (params.force_delay < 0.0 || params.length_delay < 0.0) {
    throw std::invalid_argument("neural delays must not be negative");
  }
  if (params.velocity_filter_tau < 0.0 || params.force_filter_tau < 0.0) {
    throw std::invalid_argument("afferent filter time constants must not be negative");
  }
  if (params.swing_onset_unload < 0.0) {
    throw std::invalid_argument("swing_onset_unload must not be negative");
  }
  if (params.options.stretch_reference == StretchReference::standing &&
      params.options.length_measure == LengthMeasure::absolute) {
    throw std::invalid_argument(
        "stretch_reference: standing needs length_measure deviation or normalised_deviation "
        "(an absolute length has no reference)");
  }
  if (params.swing_onset_delay < 0.0) {
    throw std::invalid_argument("swing_onset_delay must not be negative");
  }
  if (!(params.forelimb_own_load_A >= 0.0 && params.forelimb_own_load_A <= 1.0)) {
    throw std::invalid_argument("forelimb_own_load_A must be in [0, 1]");
  }
  if (params.swing_onset_unload_timeout < 0.0) {
    throw std::invalid_argument("swing_onset_unload_timeout must not be negative");
  }
  if (params.swing_min_airborne < 0.0) {
    throw std::invalid_argument("swing_min_airborne must not be negative");
  }
  if (!(params.swing_touchdown_airborne_H >= 0.0) || !(params.swing_touchdown_airborne_F >= 0.0)) {
    throw std::invalid_argument("swing_touchdown_airborne_H and _F must not be negative");
  }
  if (!(params.swing_landing_timeout_H >= 0.0) || !(params.swing_landing_timeout_F >= 0.0)) {
    throw std::invalid_argument("swing_landing_timeout_H and _F must not be negative");
  }
  for (double share : {params.pf_stance_drive_H, params.pf_stance_drive_F}) {
    if (!(share >= 0.0 && share <= 1.0))
      throw std::invalid_argument("pf_stance_drive_H and _F must be in [0, 1] (1 = all)");
  }
  if (!(params.swing_reach_onset >= 0.0 && params.swing_reach_onset <= 1.0)) {
    throw std::invalid_argument("swing_reach_onset must be in [0, 1] (1 = no reach)");
  }
  // Negative stretch or velocity gains of the support reflexes would push a stretched muscle to
  // relax and an accelerating joint to speed up: refuse them rather than run a runaway.
  for (double gain : {params.G_stance_L, params.G_stance_V, params.G_stance_Lp, params.G_stance_Vp,
                      params.G_swing_L, params.G_swing_V}) {
    if (gain < 0.0) {
      throw std::invalid_argument(
          "the postural reflex gains G_stance_L/V, G_stance_Lp/Vp, G_swing_L/V must not be "
          "negative");
    }
  }
}

}  // namespace felis::reflex
