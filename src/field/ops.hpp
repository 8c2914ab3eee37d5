#pragma once
// The ops of the expression graph, in one table (clox's style): each row names an op
// once, and the enum, its arity, its printed name and every evaluation's dispatch
// (op_dispatch.hpp) are generated from the rows. A new op is a row here and its
// arithmetic in each domain; nothing else switches over ops by hand.
//
// Each row is F(Enumerator, name): the name is the lower-case word a tape dump prints
// and the member function every domain implements.

#include <cstdint>
#include <string_view>

// Leaves carry no arithmetic: each domain builds them with constant() and coordinate().
#define IMP_LEAF_OPS(F) F(Const, const) F(X, x) F(Y, y) F(Z, z)

#define IMP_UNARY_OPS(F)                                                                  \
    F(Neg, neg) F(Abs, abs) F(Square, square) F(Sqrt, sqrt) F(Sin, sin) F(Cos, cos)     \
    F(Tan, tan) F(Asin, asin) F(Acos, acos) F(Atan, atan) F(Exp, exp) F(Log, log)        \
    F(Floor, floor) F(Ceil, ceil) F(Round, round)

#define IMP_BINARY_OPS(F)                                                                 \
    F(Add, add) F(Sub, sub) F(Mul, mul) F(Div, div) F(Min, min) F(Max, max)              \
    F(Atan2, atan2) F(Pow, pow) F(Mod, mod)

namespace imp {

#define IMP_OP_ENUMERATOR(Enumerator, name) Enumerator,
enum class Op : std::uint8_t {
    IMP_LEAF_OPS(IMP_OP_ENUMERATOR) IMP_UNARY_OPS(IMP_OP_ENUMERATOR) IMP_BINARY_OPS(IMP_OP_ENUMERATOR)
};
#undef IMP_OP_ENUMERATOR

namespace op_table {
#define IMP_OP_COUNT(Enumerator, name) +1
inline constexpr int kLeaves = 0 IMP_LEAF_OPS(IMP_OP_COUNT);
inline constexpr int kUnary = 0 IMP_UNARY_OPS(IMP_OP_COUNT);
inline constexpr int kBinary = 0 IMP_BINARY_OPS(IMP_OP_COUNT);
#undef IMP_OP_COUNT

#define IMP_OP_NAME(Enumerator, name) #name,
inline constexpr std::string_view kNames[] = {
    IMP_LEAF_OPS(IMP_OP_NAME) IMP_UNARY_OPS(IMP_OP_NAME) IMP_BINARY_OPS(IMP_OP_NAME)};
#undef IMP_OP_NAME
}  // namespace op_table

inline constexpr int kOpCount = op_table::kLeaves + op_table::kUnary + op_table::kBinary;

// Leaves come first in the enum, then the unary ops, then the binary ones.
inline constexpr int op_arity(Op op) {
    const int i = static_cast<int>(op);
    return i < op_table::kLeaves ? 0 : i < op_table::kLeaves + op_table::kUnary ? 1 : 2;
}

inline constexpr std::string_view op_name(Op op) { return op_table::kNames[static_cast<int>(op)]; }

}  // namespace imp
