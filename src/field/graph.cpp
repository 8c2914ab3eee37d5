#include "field/graph.hpp"

#include <bit>
#include <cmath>

#include "field/op_dispatch.hpp"
#include "field/real_arithmetic.hpp"
#include "field/scalar_domain.hpp"

namespace imp {

double apply_op(Op op, double a, double b) {
    ScalarDomain<RealArithmetic> real;
    double result = 0.0;
    dispatch(real, op, 0.0, result, a, b);
    return result;
}

std::size_t Graph::KeyHash::operator()(const Key& k) const noexcept {
    std::uint64_t h = static_cast<std::uint64_t>(k.op);
    h = h * 0x9E3779B97F4A7C15ull ^ k.a;
    h = h * 0x9E3779B97F4A7C15ull ^ k.b;
    h = h * 0x9E3779B97F4A7C15ull ^ k.bits;
    return static_cast<std::size_t>(h ^ (h >> 29));
}

Graph::Graph() {
    x_ = intern({Op::X});
    y_ = intern({Op::Y});
    z_ = intern({Op::Z});
}

NodeId Graph::intern(const Node& n) {
    // Constants are keyed by their bits so that 0.0 and -0.0 stay distinct.
    Key key{n.op, n.a, n.b, n.op == Op::Const ? std::bit_cast<std::uint64_t>(n.value) : 0};
    auto [it, inserted] = index_.try_emplace(key, static_cast<NodeId>(nodes_.size()));
    if (inserted) nodes_.push_back(n);
    return it->second;
}

NodeId Graph::constant(double v) { return intern({Op::Const, kNoNode, kNoNode, v}); }

NodeId Graph::unary(Op op, NodeId a) {
    if (is_constant(a)) return constant(apply_op(op, constant_value(a), 0.0));
    if (op == Op::Neg && nodes_[a].op == Op::Neg) return nodes_[a].a;
    return intern({op, a});
}

NodeId Graph::binary(Op op, NodeId a, NodeId b) {
    if (is_constant(a) && is_constant(b))
        return constant(apply_op(op, constant_value(a), constant_value(b)));
    auto is = [&](NodeId n, double v) { return is_constant(n) && constant_value(n) == v; };
    switch (op) {
    case Op::Add:
        if (is(a, 0.0)) return b;
        if (is(b, 0.0)) return a;
        break;
    case Op::Sub:
        if (is(b, 0.0)) return a;
        if (is(a, 0.0)) return neg(b);
        if (a == b) return constant(0.0);
        break;
    case Op::Mul:
        if (is(a, 1.0)) return b;
        if (is(b, 1.0)) return a;
        if (is(a, -1.0)) return neg(b);
        if (is(b, -1.0)) return neg(a);
        if (a == b) return square(a);
        break;
    case Op::Div:
        if (is(b, 1.0)) return a;
        break;
    case Op::Min: case Op::Max:
        if (a == b) return a;
        break;
    default: break;
    }
    // Commutative ops get a canonical operand order, so a|b and b|a share a node. A
    // constant goes second: a tie of min or max takes the first operand, and the
    // guards that keep a distance off its kinks (slab_distance) want the term that
    // moves, whichever node was made first.
    bool commutative = op == Op::Add || op == Op::Mul || op == Op::Min || op == Op::Max;
    if (commutative && (is_constant(a) != is_constant(b) ? is_constant(a) : b < a)) std::swap(a, b);
    return intern({op, a, b});
}

NodeId Graph::remap(NodeId root, NodeId new_x, NodeId new_y, NodeId new_z) {
    std::unordered_map<NodeId, NodeId> done;
    // Iterative post-order walk: scripts can build graphs deep enough to overflow
    // the C++ stack with recursion.
    std::vector<std::pair<NodeId, bool>> stack{{root, false}};
    while (!stack.empty()) {
        auto [id, expanded] = stack.back();
        stack.pop_back();
        if (done.count(id)) continue;
        const Node n = nodes_[id];
        if (!expanded) {
            stack.push_back({id, true});
            if (n.a != kNoNode && !done.count(n.a)) stack.push_back({n.a, false});
            if (n.b != kNoNode && !done.count(n.b)) stack.push_back({n.b, false});
            continue;
        }
        NodeId out;
        switch (n.op) {
        case Op::X: out = new_x; break;
        case Op::Y: out = new_y; break;
        case Op::Z: out = new_z; break;
        case Op::Const: out = id; break;
        default:
            out = op_arity(n.op) == 1 ? unary(n.op, done.at(n.a))
                                      : binary(n.op, done.at(n.a), done.at(n.b));
        }
        done.emplace(id, out);
    }
    return done.at(root);
}

std::size_t Graph::count_reachable(NodeId root) const {
    std::vector<bool> seen(nodes_.size(), false);
    std::vector<NodeId> stack{root};
    std::size_t count = 0;
    while (!stack.empty()) {
        NodeId id = stack.back();
        stack.pop_back();
        if (seen[id]) continue;
        seen[id] = true;
        ++count;
        if (nodes_[id].a != kNoNode) stack.push_back(nodes_[id].a);
        if (nodes_[id].b != kNoNode) stack.push_back(nodes_[id].b);
    }
    return count;
}

}  // namespace imp
