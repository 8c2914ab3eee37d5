#pragma once
// The jet (or gradient) arithmetic with a say over its branches, for finding the
// surfaces that meet at a crease. Every min, max and abs of a walk is numbered in tape order (its
// ordinal, the same in every walk of one tape). A walk may record the ordinals of
// those tied at the point (branch_ties.hpp); may be told which operand to take at
// chosen ordinals (min and max a or b, abs(u) u or -u), whatever the values say; and
// may record, per ordinal, which operand it took and the direction into the region
// where that operand is the one taken (for min(a, b) taking a, grad b - grad a: moving
// along it a falls below b). Every branch taken as the values say is
// DualArithmetic<Jet>'s own, bit for bit. Over Gradient it is the same walk without
// the Hessians: the same values, gradients and choices, bit for bit (the arithmetic
// writes them once for both; pow alone tells constants apart by the Hessian too).

#include <cstdint>
#include <vector>

#include "tape/branch_ties.hpp"
#include "tape/dual_arithmetic.hpp"

namespace imp {

// What one walk took at its min, max and abs, by ordinal.
struct BranchesTaken {
    std::vector<std::uint8_t> first;    // 1 where the result is operand a (abs: u itself)
    std::vector<glm::dvec3> towards;    // into the region where that is so
};

template <class D>
struct BranchingArithmetic : DualArithmetic<D> {
    using Base = DualArithmetic<D>;

    double tolerance = 0.0;                         // for recording ties
    std::vector<std::uint32_t>* ties = nullptr;     // where to record them; null: do not
    // By ordinal: kByValue, kFirst (a; abs: u) or kSecond (b; abs: -u). Null: by value.
    const std::vector<std::uint8_t>* forced = nullptr;
    static constexpr std::uint8_t kByValue = 0, kFirst = 1, kSecond = 2;
    BranchesTaken* taken = nullptr;                 // sized to the ordinals; null: not kept
    std::uint32_t next = 0;                         // the next min, max or abs's ordinal

    D min(const D& a, const D& b) { return choose(a, b, Base::min_takes_a(a, b), b.grad - a.grad); }
    D max(const D& a, const D& b) { return choose(a, b, Base::max_takes_a(a, b), a.grad - b.grad); }
    D abs(const D& u) {
        const std::uint32_t ordinal = next++;
        if (ties && branches_tied(u.value, -u.value, 2.0 * glm::length(u.grad), tolerance))
            ties->push_back(ordinal);
        const bool plus = u.value >= 0.0;   // where abs takes u itself
        const bool takes_u = take_first(ordinal, plus);
        if (taken) keep(ordinal, takes_u, takes_u ? u.grad : -u.grad);
        if (takes_u == plus) return Base::abs(u);
        return takes_u ? u : Base::neg(u);
    }

private:
    bool take_first(std::uint32_t ordinal, bool by_value) const {
        if (!forced || (*forced)[ordinal] == kByValue) return by_value;
        return (*forced)[ordinal] == kFirst;
    }

    void keep(std::uint32_t ordinal, bool first, glm::dvec3 towards) {
        taken->first[ordinal] = first ? 1 : 0;
        taken->towards[ordinal] = towards;
    }

    // `towards_a`: the direction in which a wins.
    D choose(const D& a, const D& b, bool takes_a, glm::dvec3 towards_a) {
        const std::uint32_t ordinal = next++;
        if (ties && branches_tied(a.value, b.value, glm::length(a.grad - b.grad), tolerance))
            ties->push_back(ordinal);
        const bool first = take_first(ordinal, takes_a);
        if (taken) keep(ordinal, first, first ? towards_a : -towards_a);
        return first ? a : b;
    }
};

using BranchingJetArithmetic = BranchingArithmetic<Jet>;
using BranchingGradientArithmetic = BranchingArithmetic<Gradient>;

}  // namespace imp
