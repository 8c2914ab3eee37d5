#pragma once
// Small helpers for running imp text in tests.

#include <sstream>
#include <string>

#include "eval/interpreter.hpp"

namespace imp::testing {

// Runs a script and returns the printed value of its last expression statement,
// or "error: <first message>".
std::string run(const std::string& text);
// Evaluates one expression in an empty scope: its display form, or "error: ...".
std::string eval(const std::string& expr);
// The script's rendered errors (empty when it ran cleanly).
std::string errors_of(const std::string& text, ErrorMode mode = ErrorMode::StopAtFirst);
// What the script printed.
std::string output_of(const std::string& text);

}  // namespace imp::testing
