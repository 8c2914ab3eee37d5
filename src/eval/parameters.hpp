#pragma once
// A script's parameters (`param NAME = DEFAULT, min: A, max: B, choices: [...]`): the
// rules for their values, the settings the command line gives them (-D NAME=VALUE),
// and what a run found, for `imp params` and the live preview.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "eval/value.hpp"
#include "parse/ast.hpp"
#include "source/source.hpp"

namespace imp {

// -D NAME=TEXT. TEXT is read as an imp expression; for a parameter whose default is a
// string, text that is not one is taken as the string itself (-D style=round).
struct ParameterSetting {
    std::string name;
    std::string text;
};

// Splits "NAME=TEXT"; nullopt when there is no `=` or NAME is not a name.
std::optional<ParameterSetting> parse_parameter_setting(std::string_view argument);

struct ScriptParameter {
    std::string name;
    std::string description;
    Value default_value;
    Value value;                      // the default, or the value set on the command line
    std::optional<double> min, max;   // numbers only
    std::vector<Value> choices;       // empty: any value of the default's type
    Span span;                        // the name, where it is declared
    bool set = false;                 // from the command line
};

// The names of the parameters a program declares at its top level, in order (to check
// -D names before the script runs).
std::vector<std::string> declared_parameters(const Program& program);

// What is wrong with a parameter's declared default and options, or "" when nothing.
// `p` holds the evaluated default and options.
std::string check_parameter_declaration(const ScriptParameter& p);
// What is wrong with `value` as a setting of `p`, or "".
std::string check_parameter_value(const ScriptParameter& p, const Value& value);

}  // namespace imp
