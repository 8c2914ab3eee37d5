// Tape simplification per box: min/max instructions whose branch an interval
// evaluation decided are replaced by that branch, and what nothing reads any more is
// dropped. Works on the tape's SSA form, then allocates slots afresh.

#include <stdexcept>
#include <string>

#include "tape/tape.hpp"

namespace imp {

Tape Tape::simplified(const std::vector<Choice>& choices) const {
    if (choices.size() != choices_)
        throw std::invalid_argument("Tape::simplified: got " + std::to_string(choices.size()) +
                                    " choices for a tape with " + std::to_string(choices_) +
                                    " min/max instructions");
    const std::size_t n = ssa_.size();
    if (n == 0) return *this;

    // Forward: value_of[i] is the instruction whose value instruction i now equals
    // (itself, or the decided branch of a min/max, followed through chains).
    std::vector<std::uint32_t> value_of(n);
    std::size_t choice = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
        const SsaInstruction& s = ssa_[i];
        value_of[i] = i;
        if (s.op == Op::Min || s.op == Op::Max) {
            const Choice c = choices[choice++];
            if (c == Choice::Left) value_of[i] = value_of[s.a];
            if (c == Choice::Right) value_of[i] = value_of[s.b];
        }
    }

    // Backward: mark what the (possibly forwarded) result still reads.
    std::vector<bool> live(n, false);
    live[value_of[n - 1]] = true;
    for (std::size_t k = n; k-- > 0;) {
        if (!live[k] || value_of[k] != k) continue;
        const int arity = op_arity(ssa_[k].op);
        if (arity >= 1) live[value_of[ssa_[k].a]] = true;
        if (arity == 2) live[value_of[ssa_[k].b]] = true;
    }

    // Emit the live instructions in their old order, renumbered. The forwarded
    // result is the highest live index, so it lands last, as allocate_slots expects.
    Tape out;
    std::size_t kept = 0;
    for (std::uint32_t i = 0; i < n; ++i) kept += live[i] && value_of[i] == i ? 1 : 0;
    out.ssa_.reserve(kept);   // exactly: a tape kept per box should hold no slack
    std::vector<std::uint32_t> renumbered(n, 0);
    for (std::uint32_t i = 0; i < n; ++i) {
        if (!live[i] || value_of[i] != i) continue;
        SsaInstruction s = ssa_[i];
        const int arity = op_arity(s.op);
        if (arity >= 1) s.a = renumbered[value_of[s.a]];
        if (arity == 2) s.b = renumbered[value_of[s.b]];
        renumbered[i] = static_cast<std::uint32_t>(out.ssa_.size());
        out.ssa_.push_back(s);
    }
    out.allocate_slots();
    return out;
}

}  // namespace imp
