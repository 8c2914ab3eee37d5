#include "field/graph.hpp"

#include <bit>
#include <cmath>

namespace imp {

std::string_view op_name(Op op) {
    switch (op) {
    case Op::Const: return "const";
    case Op::X: return "x";
    case Op::Y: return "y";
    case Op::Z: return "z";
    case Op::Neg: return "neg";
    case Op::Abs: return "abs";
    case Op::Square: return "square";
    case Op::Sqrt: return "sqrt";
    case Op::Sin: return "sin";
    case Op::Cos: return "cos";
    case Op::Tan: return "tan";
    case Op::Asin: return "asin";
    case Op::Acos: return "acos";
    case Op::Atan: return "atan";
    case Op::Exp: return "exp";
    case Op::Log: return "log";
    case Op::Floor: return "floor";
    case Op::Ceil: return "ceil";
    case Op::Round: return "round";
    case Op::Add: return "add";
    case Op::Sub: return "sub";
    case Op::Mul: return "mul";
    case Op::Div: return "div";
    case Op::Min: return "min";
    case Op::Max: return "max";
    case Op::Atan2: return "atan2";
    case Op::Pow: return "pow";
    case Op::Mod: return "mod";
    }
    return "?";
}

double apply_op(Op op, double a, double b) {
    switch (op) {
    case Op::Neg: return -a;
    case Op::Abs: return std::fabs(a);
    case Op::Square: return a * a;
    case Op::Sqrt: return std::sqrt(a);
    case Op::Sin: return std::sin(a);
    case Op::Cos: return std::cos(a);
    case Op::Tan: return std::tan(a);
    case Op::Asin: return std::asin(a);
    case Op::Acos: return std::acos(a);
    case Op::Atan: return std::atan(a);
    case Op::Exp: return std::exp(a);
    case Op::Log: return std::log(a);
    case Op::Floor: return std::floor(a);
    case Op::Ceil: return std::ceil(a);
    case Op::Round: return std::round(a);
    case Op::Add: return a + b;
    case Op::Sub: return a - b;
    case Op::Mul: return a * b;
    case Op::Div: return a / b;
    case Op::Min: return std::fmin(a, b);
    case Op::Max: return std::fmax(a, b);
    case Op::Atan2: return std::atan2(a, b);
    case Op::Pow: return std::pow(a, b);
    // Floored modulo, so that the result takes the sign of the divisor (as in Python).
    case Op::Mod: return a - b * std::floor(a / b);
    case Op::Const: case Op::X: case Op::Y: case Op::Z: break;
    }
    return 0.0;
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
    // Commutative ops get a canonical operand order, so a|b and b|a share a node.
    bool commutative = op == Op::Add || op == Op::Mul || op == Op::Min || op == Op::Max;
    if (commutative && b < a) std::swap(a, b);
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
