#include "field/adopt.hpp"

#include <unordered_map>
#include <vector>

#include "field/copy_pattern.hpp"

namespace imp {

NodeId copy_subgraph(const Graph& from, NodeId root, Graph& into) {
    std::unordered_map<NodeId, NodeId> done;
    // Iterative post-order, as in Graph::remap: deep graphs must not overflow the stack.
    std::vector<std::pair<NodeId, bool>> stack{{root, false}};
    while (!stack.empty()) {
        auto [id, expanded] = stack.back();
        stack.pop_back();
        if (done.count(id)) continue;
        const Node n = from.node(id);
        if (!expanded) {
            stack.push_back({id, true});
            if (n.a != kNoNode && !done.count(n.a)) stack.push_back({n.a, false});
            if (n.b != kNoNode && !done.count(n.b)) stack.push_back({n.b, false});
            continue;
        }
        NodeId out;
        switch (n.op) {
        case Op::X: out = into.x(); break;
        case Op::Y: out = into.y(); break;
        case Op::Z: out = into.z(); break;
        case Op::Const: out = into.constant(n.value); break;
        default:
            out = op_arity(n.op) == 1 ? into.unary(n.op, done.at(n.a))
                                      : into.binary(n.op, done.at(n.a), done.at(n.b));
        }
        done.emplace(id, out);
    }
    return done.at(root);
}

Shape adopt(const Shape& s, const std::shared_ptr<Graph>& g) {
    if (s.graph == g) return s;
    Shape out = s;
    out.graph = g;
    out.node = copy_subgraph(*s.graph, s.node, *g);
    out.copies = nullptr;
    if (const CopyPattern* copies = copies_apart(s)) {
        auto adopted = std::make_shared<CopyPattern>(*copies);
        adopted->whole = out.node;
        adopted->first = adopt(copies->first, g);
        out.copies = std::move(adopted);
    }
    return out;
}

}  // namespace imp
