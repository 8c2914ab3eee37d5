#pragma once
// A shape's expression graph compiled to a flat instruction tape: the nodes reachable
// from the root in topological order, each writing one slot. Every evaluator in
// evaluators.hpp walks this same tape with a switch per instruction (no virtual
// calls), so a new kind of evaluation is a new loop over the tape, not a rewrite.

#include <cstdint>
#include <vector>

#include "field/graph.hpp"

namespace imp {

struct Instruction {
    Op op;
    std::uint32_t out;   // slot written
    std::uint32_t a;     // operand slots (unused ones are 0)
    std::uint32_t b;
    double constant;     // Op::Const only
};

class Tape {
public:
    static Tape compile(const Graph& graph, NodeId root);

    const std::vector<Instruction>& instructions() const { return code_; }
    std::uint32_t slot_count() const { return slots_; }
    std::uint32_t result_slot() const { return result_; }
    std::size_t size() const { return code_.size(); }

private:
    std::vector<Instruction> code_;
    std::uint32_t slots_ = 0;
    std::uint32_t result_ = 0;
};

}  // namespace imp
