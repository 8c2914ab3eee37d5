#pragma once
// The expression graph every shape lowers to: a DAG over x, y, z and constants.
// Nodes are hash-consed, so building the same subexpression twice yields the same
// id; `a | a` therefore shares all of `a`. The graph is append-only, which lets
// shapes, tapes and closures hold plain NodeIds into it.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "field/ops.hpp"

namespace imp {

using NodeId = std::uint32_t;
inline constexpr NodeId kNoNode = ~NodeId{0};

struct Node {
    Op op;
    NodeId a = kNoNode;   // first operand (unary and binary ops)
    NodeId b = kNoNode;   // second operand (binary ops)
    double value = 0.0;   // Op::Const only
};

class Graph {
public:
    Graph();

    NodeId x() const { return x_; }
    NodeId y() const { return y_; }
    NodeId z() const { return z_; }
    NodeId constant(double v);
    NodeId unary(Op op, NodeId a);
    NodeId binary(Op op, NodeId a, NodeId b);

    // Convenience builders, with the algebraic simplifications that keep graphs small.
    NodeId add(NodeId a, NodeId b) { return binary(Op::Add, a, b); }
    NodeId sub(NodeId a, NodeId b) { return binary(Op::Sub, a, b); }
    NodeId mul(NodeId a, NodeId b) { return binary(Op::Mul, a, b); }
    NodeId div(NodeId a, NodeId b) { return binary(Op::Div, a, b); }
    NodeId min(NodeId a, NodeId b) { return binary(Op::Min, a, b); }
    NodeId max(NodeId a, NodeId b) { return binary(Op::Max, a, b); }
    NodeId neg(NodeId a) { return unary(Op::Neg, a); }
    NodeId abs(NodeId a) { return unary(Op::Abs, a); }
    NodeId square(NodeId a) { return unary(Op::Square, a); }
    NodeId sqrt(NodeId a) { return unary(Op::Sqrt, a); }

    // Substitutes x, y, z in the subgraph under `root` (memoised, so shared
    // subexpressions stay shared). This is how transforms compose: f(M^-1 p).
    NodeId remap(NodeId root, NodeId new_x, NodeId new_y, NodeId new_z);

    const Node& node(NodeId id) const { return nodes_[id]; }
    std::size_t size() const { return nodes_.size(); }
    bool is_constant(NodeId id) const { return nodes_[id].op == Op::Const; }
    double constant_value(NodeId id) const { return nodes_[id].value; }

    // Number of distinct nodes reachable from root (what a shape "costs").
    std::size_t count_reachable(NodeId root) const;

private:
    NodeId intern(const Node& n);

    struct Key {
        Op op; NodeId a, b; std::uint64_t bits;
        bool operator==(const Key&) const = default;
    };
    struct KeyHash { std::size_t operator()(const Key& k) const noexcept; };

    std::vector<Node> nodes_;
    std::unordered_map<Key, NodeId, KeyHash> index_;
    NodeId x_, y_, z_;
};

// Evaluates one op on doubles (real_arithmetic.hpp), as constant folding does; b is
// ignored by unary ops, and leaves give 0.
double apply_op(Op op, double a, double b);

}  // namespace imp
