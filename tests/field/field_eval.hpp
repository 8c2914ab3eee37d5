#pragma once
// Test helper: evaluates a shape's graph at a point directly from the graph, with
// imp::apply_op, so the shape library is tested without the tape.

#include <random>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "field/shape.hpp"

namespace imp::test {

inline double field_at(const Graph& g, NodeId root, glm::dvec3 p) {
    std::unordered_map<NodeId, double> done;
    std::vector<std::pair<NodeId, bool>> stack{{root, false}};
    while (!stack.empty()) {
        auto [id, expanded] = stack.back();
        stack.pop_back();
        if (done.count(id)) continue;
        const Node& n = g.node(id);
        if (!expanded) {
            stack.push_back({id, true});
            if (n.a != kNoNode) stack.push_back({n.a, false});
            if (n.b != kNoNode) stack.push_back({n.b, false});
            continue;
        }
        double v = 0.0;
        switch (n.op) {
        case Op::X: v = p.x; break;
        case Op::Y: v = p.y; break;
        case Op::Z: v = p.z; break;
        case Op::Const: v = n.value; break;
        default:
            v = apply_op(n.op, done.at(n.a), n.b == kNoNode ? 0.0 : done.at(n.b));
        }
        done.emplace(id, v);
    }
    return done.at(root);
}

inline double field_at(const Shape& s, glm::dvec3 p) { return field_at(*s.graph, s.node, p); }

// p^T Q p with p = (x, y, z, 1).
inline double quadric_form(const glm::dmat4& q, glm::dvec3 p) {
    const glm::dvec4 h(p, 1.0);
    return glm::dot(h, q * h);
}

// Deterministic points in [-extent, extent]^3.
inline std::vector<glm::dvec3> sample_points(int n, double extent, unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-extent, extent);
    std::vector<glm::dvec3> out;
    for (int i = 0; i < n; ++i) out.push_back({u(rng), u(rng), u(rng)});
    return out;
}

}  // namespace imp::test
