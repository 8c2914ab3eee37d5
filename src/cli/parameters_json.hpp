#pragma once
// A script's parameters as JSON (`imp params --json`, and the live preview's page).

#include <vector>

#include <nlohmann/json.hpp>

#include "eval/parameters.hpp"
#include "source/source.hpp"

namespace imp::cli {

// {"parameters": [{"name", "type", "value", "default", "text", "set", "min", "max",
// "choices", "description", "line", "column"}, ...]}: "text" is the value as imp
// source, ready to give back as -D NAME=TEXT; min, max and choices only where declared.
nlohmann::json parameters_json(const std::vector<ScriptParameter>& parameters, const SourceMap& sources);

}  // namespace imp::cli
