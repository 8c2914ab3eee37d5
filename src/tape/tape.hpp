#pragma once
// A shape's expression graph compiled to a flat instruction tape: the nodes reachable
// from the root in topological order, each writing one slot. Every evaluator in
// evaluators.hpp walks this same tape with the one walk of walk.hpp (no virtual
// calls), so a new kind of evaluation is a new domain, not a rewrite.
//
// Slots are registers: a slot whose value has no later reader is handed to the next
// instruction that needs one, so a tape of a million instructions may need only a few
// dozen slots, and every evaluator's scratch memory stays in cache. An instruction's
// output slot never equals one of its operand slots, so evaluators may write the
// result while reading the operands (the batch evaluator relies on this for its
// __restrict lane loops).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "field/graph.hpp"

namespace imp {

// The most instructions a tape may have: far beyond any modelled shape, and well
// inside the 32-bit indices its instructions use.
inline constexpr std::size_t kMaxTapeInstructions = std::size_t{1} << 24;

struct Instruction {
    Op op;
    std::uint32_t out;   // slot written
    std::uint32_t a;     // operand slots (unused ones are 0)
    std::uint32_t b;
    double constant;     // Op::Const only
};

// What interval evaluation proved about one min/max instruction over a box: whether
// the result is always its left operand, always its right one, or may be either.
enum class Choice : std::uint8_t { Both, Left, Right };

class Tape {
public:
    // Throws std::invalid_argument when root is not a node of graph.
    // Throws std::length_error past max_instructions (a field too large to evaluate).
    static Tape compile(const Graph& graph, NodeId root, std::size_t max_instructions = kMaxTapeInstructions);

    const std::vector<Instruction>& instructions() const { return code_; }
    std::uint32_t slot_count() const { return slots_; }
    std::uint32_t result_slot() const { return result_; }
    std::size_t size() const { return code_.size(); }
    bool empty() const { return code_.empty(); }

    // Number of min/max instructions. Choice arrays have one entry per such
    // instruction, in tape order (see IntervalEvaluator::choices()).
    std::uint32_t choice_count() const { return choices_; }

    // A shorter tape that computes the same function wherever `choices` hold (in the
    // box an interval evaluation proved them for): each min/max with a decided branch
    // becomes that branch, and instructions no longer needed are dropped. Slots are
    // allocated afresh. Throws std::invalid_argument if choices.size() differs from
    // choice_count().
    Tape simplified(const std::vector<Choice>& choices) const;

private:
    // Builds code_ from ssa_ (which names operands by instruction index): assigns
    // slots by liveness and counts min/max instructions.
    void allocate_slots();

    struct SsaInstruction {
        Op op;
        std::uint32_t a;   // instruction indices of the operands (unused: 0)
        std::uint32_t b;
        double constant;
    };

    std::vector<SsaInstruction> ssa_;   // the tape before register allocation
    std::vector<Instruction> code_;
    std::uint32_t slots_ = 0;
    std::uint32_t result_ = 0;
    std::uint32_t choices_ = 0;
};

}  // namespace imp
