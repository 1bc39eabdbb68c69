// The controller's parameters and interpretation options, by name, as plain numbers. Each is
// listed once: the paper's (Table I and the symbols of eqs 1-27) in paper_parameters.def, our
// additions in our_parameters.def, the options in controller_options.def. Those lists generate the
// fields below with their defaults, the name/doc tables of controller_params.cpp and
// configs/params/paper.yaml (parameter_defaults.hpp; `felis params --write-defaults`).
// Defaults are the paper's optimised values (Table I) where it prints one; the others carry our
// documented choice. Units of the gains follow the signal units chosen in InterpretationOptions:
// "per F" means per force-signal unit (default: per body weight), "per l" per length-signal unit
// (default: metre of l_CE - l_opt). How each ambiguity was read and why: docs/model.md (Reflex
// laws).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace felis::reflex {

// --- Interpretation options: one enum per ambiguity a reasonable reader could settle differently,
//     and one per option of our extensions (controller_options.def) ---
// clang-format off
#define FELIS_ENUM(Type) enum class Type {
#define FELIS_CHOICE(name) name,
#define FELIS_END_ENUM };
// clang-format on
#include "engine/reflex/controller_options.def"

struct InterpretationOptions {
#define FELIS_OPTION(field, Type, default_choice, origin, note) Type field = Type::default_choice;
#include "engine/reflex/controller_options.def"
};

struct ControllerParams {
#define FELIS_PARAMETER_FIELD(name, value) double name = value;
#define FELIS_TABLE_I(name, value, lower, upper, doc, note) FELIS_PARAMETER_FIELD(name, value)
#define FELIS_FREE(name, value, lower, upper, doc, note) FELIS_PARAMETER_FIELD(name, value)
#define FELIS_TIED(name, primary, value, doc, note) FELIS_PARAMETER_FIELD(name, value)
#define FELIS_UNPRINTED(name, value, doc, note) FELIS_PARAMETER_FIELD(name, value)
#define FELIS_OURS(name, value, doc, note) FELIS_PARAMETER_FIELD(name, value)
#include "engine/reflex/controller_parameters.def"
#undef FELIS_PARAMETER_FIELD

  InterpretationOptions options;
};

// Lowest and highest stimulation a muscle accepts (Geyer & Herr 2010).
constexpr double kMinStimulation = 0.01;
constexpr double kMaxStimulation = 1.0;

// Whether a parameter or option is the paper's (Table I, the printed laws, a reading of them) or
// one of our additions (our_parameters.def, the options of our extensions).
enum class Origin { paper, ours };

// One entry of the parameter list (controller_parameters.def), with everything the list says.
struct ParameterSpec {
  const char* name;                 // the field's spelling, e.g. "G_BFA_LS"
  double ControllerParams::*field;  // the field
  double value;                     // its default
  const char* value_text;           // the default as the list writes it (Table I: "0.230")
  bool free;                        // the paper optimises it, in [lower, upper]
  double lower, upper;              // that search range (free only)
  const char* lower_text;           // the range as the list writes it (free only)
  const char* upper_text;
  bool printed;                             // Table I prints `value` (paper.yaml's `paper:`)
  const char* primary;                      // second symbol of a two-symbol Table I row: the
  double ControllerParams::*primary_field;  // first one, which it copies when tied (else nullptr)
  Origin origin;
  const char* doc;   // paper symbol, equation, unit
  const char* note;  // where the value comes from (paper.yaml's comment)
};
// Every parameter, in list order (paper.yaml's order).
const std::vector<ParameterSpec>& controller_parameter_specs();

// A named numeric parameter bound to one field of a ControllerParams.
struct NamedParameter {
  std::string name;  // ASCII, e.g. "G_BFA_LS"
  double* value;     // the field
  std::string doc;   // paper symbol, equation, unit
};

// A named interpretation option bound to one enum field of a ControllerParams.
struct NamedOption {
  std::string name;                  // e.g. "stretch_force_combination"
  std::vector<std::string> choices;  // accepted spellings; choices[0] is the printed/default one
  std::string doc;                   // what the default means (paper.yaml's comment)
  Origin origin = Origin::paper;
  std::function<std::string()> get;             // current choice
  std::function<bool(const std::string&)> set;  // false (and no change) for an unknown choice
};

// Every double field of `params`, by name, in list order (for YAML files and the optimiser).
std::vector<NamedParameter> controller_parameter_table(ControllerParams& params);
// Every option of params.options, by name, in list order.
std::vector<NamedOption> controller_option_table(ControllerParams& params);

// Pairs (primary, secondary) of Table I rows that print two symbols with one value (the FELIS_TIED
// entries of the list).
struct SharedRow {
  const char* primary;
  const char* secondary;
};
const std::vector<SharedRow>& shared_table_rows();

// With options.shared_table_rows == tied, returns a copy where every secondary symbol of a shared
// row equals its primary (e.g. G_IP_LS = G_BFA_LS); otherwise returns params unchanged.
// ReflexController applies this; the pure stimulation laws use the fields as given.
ControllerParams resolve_shared_rows(const ControllerParams& params);

// Throws std::invalid_argument when a value cannot work (stance_F_off >= stance_F_on, negative
// delays, a non-finite value).
void validate(const ControllerParams& params);

}  // namespace felis::reflex
