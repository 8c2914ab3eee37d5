#pragma once
// Helpers shared by the tape tests: the list of ops and graphs that use each one.

#include <array>
#include <vector>

#include "field/graph.hpp"

namespace imp::test {

// From the op table, so that a new op is tested by every suite that walks these.
#define IMP_TEST_OP(Enumerator, name) Op::Enumerator,
inline constexpr std::array kUnaryOps{IMP_UNARY_OPS(IMP_TEST_OP)};
inline constexpr std::array kBinaryOps{IMP_BINARY_OPS(IMP_TEST_OP)};
#undef IMP_TEST_OP

// op(x) or op(x, y): the graph's own builders would fold nothing here, since x and y
// are not constants.
inline NodeId apply_to_xy(Graph& g, Op op) {
    return op_arity(op) == 1 ? g.unary(op, g.x()) : g.binary(op, g.x(), g.y());
}

}  // namespace imp::test
