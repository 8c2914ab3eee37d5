#pragma once
// The meaning of imp's operators on values.
//
//   numbers   - + * / % arithmetic (IEEE: 1 / 0 is inf), comparisons
//   fields    the same arithmetic, building graph nodes (numbers mix in freely)
//   vectors   + and - element-wise, * and / with a scalar (number or field)
//   strings   + joins
//   shapes    | union, & intersection, - difference, unary - complement
//   bools     ! && ||  (&& and || short-circuit; the interpreter handles that)
//   any       == and != (structural equality)

#include "eval/value.hpp"
#include "field/graph.hpp"
#include "parse/ast.hpp"

namespace imp {

// Both raise ScriptError at op_span with a message naming the operator and types.
Value apply_unary(UnaryOp op, const Value& operand, Span op_span);
Value apply_binary(BinaryOp op, const Value& left, const Value& right, Span op_span);

// How imp writes what other tools spell with `op` on two solids: "; for the union of
// two shapes write `a | b`" for `+` and `||`, the intersection for `*` and `&&`, and
// nothing for the rest.
std::string_view shape_operator_hint(BinaryOp op);

// A one-argument graph op (sqrt, sin, ...) on a number, a field, or element-wise on
// a vector of those. Returns nullopt when the value is none of these.
std::optional<Value> apply_math(Op op, const Value& v);
// A two-argument graph op (min, max, pow, atan2) on numbers and fields.
std::optional<Value> apply_math(Op op, const Value& a, const Value& b);

// A number or a field: what arithmetic with fields accepts.
inline bool is_scalar(const Value& v) { return v.is_number() || v.is_field(); }

}  // namespace imp
