#pragma once
// What a mesh command can mesh, one rule for `imp mesh`, `imp view` and the REPL's
// `:mesh`: a shape, or a field, which is meshed as an unbounded shape (inside
// --bounds).

#include <optional>
#include <string>

#include "eval/value.hpp"
#include "field/shape.hpp"

namespace imp {

struct Meshable {
    std::optional<Shape> shape;   // none: `problem` says what the value is instead
    std::string problem;          // "a number, not a shape or a field"
};

Meshable meshable(const Value& value);

}  // namespace imp
