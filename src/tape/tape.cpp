#include "tape/tape.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace imp {

namespace {

constexpr std::uint32_t kUnvisited = std::numeric_limits<std::uint32_t>::max();

}  // namespace

Tape Tape::compile(const Graph& graph, NodeId root, std::size_t max_instructions) {
    if (root >= graph.size())
        throw std::invalid_argument("Tape::compile: node " + std::to_string(root) +
                                    " is not in the graph (it has " +
                                    std::to_string(graph.size()) + " nodes)");

    // Iterative post-order walk (graphs can be far deeper than the C++ stack), so
    // every node is emitted after its operands and right before its first use, which
    // keeps live ranges short. position[id] is the node's instruction index.
    std::vector<std::uint32_t> position(graph.size(), kUnvisited);
    Tape tape;
    std::vector<std::pair<NodeId, bool>> stack{{root, false}};
    while (!stack.empty()) {
        auto [id, operands_done] = stack.back();
        stack.pop_back();
        if (position[id] != kUnvisited) continue;
        const Node& n = graph.node(id);
        const int arity = op_arity(n.op);
        if (!operands_done) {
            stack.push_back({id, true});
            // Pushed b first so that a is emitted first, matching reading order.
            if (arity == 2 && position[n.b] == kUnvisited) stack.push_back({n.b, false});
            if (arity >= 1 && position[n.a] == kUnvisited) stack.push_back({n.a, false});
            continue;
        }
        SsaInstruction ins{n.op, 0, 0, n.op == Op::Const ? n.value : 0.0};
        if (arity >= 1) ins.a = position[n.a];
        if (arity == 2) ins.b = position[n.b];
        if (tape.ssa_.size() >= max_instructions)
            throw std::length_error("the shape's field needs more than " + std::to_string(max_instructions) +
                                    " instructions to evaluate; imp evaluates fields of at most that many");
        position[id] = static_cast<std::uint32_t>(tape.ssa_.size());
        tape.ssa_.push_back(ins);
    }
    tape.allocate_slots();
    return tape;
}

void Tape::allocate_slots() {
    const std::size_t n = ssa_.size();
    // last_use[i]: the last instruction that reads instruction i's value. The result
    // (the last instruction) stays live to the end.
    std::vector<std::uint32_t> last_use(n, 0);
    for (std::uint32_t i = 0; i < n; ++i) {
        const int arity = op_arity(ssa_[i].op);
        if (arity >= 1) last_use[ssa_[i].a] = i;
        if (arity == 2) last_use[ssa_[i].b] = i;
    }
    if (n > 0) last_use[n - 1] = kUnvisited;

    code_.clear();
    code_.reserve(n);
    slots_ = 0;
    choices_ = 0;
    std::vector<std::uint32_t> slot_of(n, 0);
    std::vector<std::uint32_t> free_slots;   // a stack: the most recently freed is reused first
    for (std::uint32_t i = 0; i < n; ++i) {
        const SsaInstruction& s = ssa_[i];
        const int arity = op_arity(s.op);
        Instruction ins{s.op, 0, 0, 0, s.constant};
        if (arity >= 1) ins.a = slot_of[s.a];
        if (arity == 2) ins.b = slot_of[s.b];
        // The output slot is taken before the operands' slots are freed, so it never
        // aliases an operand.
        if (free_slots.empty()) {
            ins.out = slots_++;
        } else {
            ins.out = free_slots.back();
            free_slots.pop_back();
        }
        slot_of[i] = ins.out;
        if (arity >= 1 && last_use[s.a] == i) free_slots.push_back(slot_of[s.a]);
        if (arity == 2 && last_use[s.b] == i && s.b != s.a) free_slots.push_back(slot_of[s.b]);
        if (s.op == Op::Min || s.op == Op::Max) ++choices_;
        code_.push_back(ins);
    }
    result_ = n > 0 ? code_.back().out : 0;
}

}  // namespace imp
