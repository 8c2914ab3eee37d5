#pragma once
// Helpers shared by the tape tests: the list of ops and graphs that use each one.

#include <array>
#include <vector>

#include "field/graph.hpp"

namespace imp::test {

inline constexpr std::array kUnaryOps{
    Op::Neg, Op::Abs, Op::Square, Op::Sqrt, Op::Sin,   Op::Cos,  Op::Tan, Op::Asin,
    Op::Acos, Op::Atan, Op::Exp, Op::Log, Op::Floor, Op::Ceil, Op::Round,
};

inline constexpr std::array kBinaryOps{
    Op::Add, Op::Sub, Op::Mul, Op::Div, Op::Min, Op::Max, Op::Atan2, Op::Pow, Op::Mod,
};

// op(x) or op(x, y): the graph's own builders would fold nothing here, since x and y
// are not constants.
inline NodeId apply_to_xy(Graph& g, Op op) {
    return op_arity(op) == 1 ? g.unary(op, g.x()) : g.binary(op, g.x(), g.y());
}

}  // namespace imp::test
