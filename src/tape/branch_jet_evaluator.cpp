// The branch jet evaluator: the jet walk with BranchingJetArithmetic, and the search
// over the ways the tied branches at a point may go.

#include <algorithm>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "tape/branch_arithmetic.hpp"
#include "tape/common_direction.hpp"
#include "tape/evaluators.hpp"
#include "tape/scalar_walk.hpp"

namespace imp {

namespace {

bool branches(Op op) { return op == Op::Min || op == Op::Max || op == Op::Abs; }

// The same bits: a jet is a new side only if some number in it differs (NaN included).
bool same_jet(const Jet& a, const Jet& b) { return std::memcmp(&a, &b, sizeof(Jet)) == 0; }

constexpr std::uint32_t kNotABranch = ~0u;

}  // namespace

// One walk of the search, with the ties whose bits are set in its flips taking the
// other operand than the field's own walk took: its jet (or gradient), which of the
// ties its result depends on (bits likewise), and whether a neighbourhood takes all of
// their branches.
template <class D>
struct BranchJetEvaluator::Walked {
    D jet;
    std::uint32_t live = 0;
    bool realised = false;
};

BranchJetEvaluator::BranchJetEvaluator(const Tape& tape)
    : tape_(tape), slots_(tape.slot_count()), needed_(tape.slot_count()) {
    if (tape.empty()) throw std::invalid_argument("BranchJetEvaluator: the tape is empty");
    for (const Instruction& in : tape.instructions()) {
        branch_ordinal_.push_back(branches(in.op) ? static_cast<std::uint32_t>(branch_ops_++) : kNotABranch);
        gradients_match_jets_ = gradients_match_jets_ && in.op != Op::Pow;
    }
    forced_.assign(branch_ops_, BranchingJetArithmetic::kByValue);
    taken_.first.assign(branch_ops_, 0);
    taken_.towards.assign(branch_ops_, glm::dvec3(0.0));
    live_.assign(branch_ops_, 0);
}

template <class D>
D BranchJetEvaluator::own_walk(glm::dvec3 p, double tolerance, std::vector<D>& slots) {
    point_ = p;
    // The last search's choices, undone.
    for (std::uint32_t ordinal : ties_) forced_[ordinal] = BranchingJetArithmetic::kByValue;
    ties_.clear();
    BranchingArithmetic<D> arithmetic;
    arithmetic.point = p;
    arithmetic.tolerance = tolerance;
    arithmetic.ties = &ties_;
    arithmetic.taken = &taken_;
    const D result = walk_scalar(tape_, slots, arithmetic);
    taken_is_own_ = true;
    own_first_.clear();
    for (std::uint32_t ordinal : ties_) own_first_.push_back(taken_.first[ordinal]);
    return result;
}

Jet BranchJetEvaluator::eval(glm::dvec3 p, double tolerance) {
    jet_ = own_walk(p, tolerance, slots_);
    return jet_;
}

template <class D>
BranchJetEvaluator::Walked<D> BranchJetEvaluator::walk_with(std::uint32_t flips, std::vector<D>& slots) {
    const std::size_t ties = std::min(ties_.size(), kMaxTies);
    for (std::size_t t = 0; t < ties; ++t) {
        const bool first = (own_first_[t] != 0) != (((flips >> t) & 1u) != 0);
        forced_[ties_[t]] = first ? BranchingJetArithmetic::kFirst : BranchingJetArithmetic::kSecond;
    }
    BranchingArithmetic<D> arithmetic;
    arithmetic.point = point_;
    arithmetic.forced = &forced_;
    arithmetic.taken = &taken_;
    taken_is_own_ = flips == 0;
    return walked(walk_scalar(tape_, slots, arithmetic));
}

template <class D>
BranchJetEvaluator::Walked<D> BranchJetEvaluator::walked(const D& jet) {
    Walked<D> w;
    w.jet = jet;
    // Back from the result, the slots it reads: through a min or max only the operand
    // taken. A branch op whose slot is needed is one the result depends on.
    const std::vector<Instruction>& code = tape_.instructions();
    std::fill(needed_.begin(), needed_.end(), std::uint8_t{0});
    needed_[tape_.result_slot()] = 1;
    std::fill(live_.begin(), live_.end(), std::uint8_t{0});
    for (std::size_t i = code.size(); i-- > 0;) {
        const Instruction& in = code[i];
        if (!needed_[in.out]) continue;
        needed_[in.out] = 0;
        const int arity = op_arity(in.op);
        const std::uint32_t ordinal = branch_ordinal_[i];
        if (ordinal != kNotABranch) live_[ordinal] = 1;
        if (arity == 2 && (in.op == Op::Min || in.op == Op::Max)) {
            needed_[taken_.first[ordinal] ? in.a : in.b] = 1;
        } else {
            if (arity >= 1) needed_[in.a] = 1;
            if (arity == 2) needed_[in.b] = 1;
        }
    }
    regions_.clear();
    const std::size_t ties = std::min(ties_.size(), kMaxTies);
    for (std::size_t t = 0; t < ties; ++t) {
        if (!live_[ties_[t]]) continue;
        w.live |= 1u << t;
        regions_.push_back(taken_.towards[ties_[t]]);
    }
    w.realised = common_direction(regions_);
    return w;
}

template <class D, class Keep>
void BranchJetEvaluator::search(const D& own_value, std::vector<D>& slots, Keep&& keep) {
    // Flips count only at live ties: a choice is its flips there. The field's own
    // choices are the own walk's, whose branches are still recorded unless a search
    // after it walked others.
    const Walked<D> own = taken_is_own_ ? walked(own_value) : walk_with<D>(0, slots);
    keep(own);
    frontier_.assign(1, {0u, own.live});   // flips, live ties
    seen_.assign(1, 0u);
    const auto seen = [this](std::uint32_t choice) { return std::find(seen_.begin(), seen_.end(), choice) != seen_.end(); };
    const std::size_t ties = std::min(ties_.size(), kMaxTies);
    std::size_t walks = 1;
    for (std::size_t next_state = 0; next_state < frontier_.size() && walks < kMaxWalks; ++next_state) {
        const auto [flips, live] = frontier_[next_state];
        for (std::size_t k = 0; k < ties && walks < kMaxWalks; ++k) {
            if (!((live >> k) & 1u)) continue;
            const std::uint32_t next = flips ^ (1u << k);
            // A choice already made is walked again only to be dropped.
            if (seen(next)) continue;
            const Walked<D> w = walk_with<D>(next, slots);
            ++walks;
            const std::uint32_t choice = next & w.live;
            if (seen(choice)) continue;
            seen_.push_back(choice);
            keep(w);
            frontier_.emplace_back(choice, w.live);
        }
    }
}

std::vector<Jet> BranchJetEvaluator::branch_jets() {
    if (ties_.empty()) return {jet_};
    std::vector<Jet> found;
    search(jet_, slots_, [&found](const Walked<Jet>& w) {
        if (w.realised && std::none_of(found.begin(), found.end(), [&](const Jet& j) { return same_jet(j, w.jet); }))
            found.push_back(w.jet);
    });
    return found;
}

std::optional<std::vector<glm::dvec3>> BranchJetEvaluator::side_gradients(glm::dvec3 p, double tolerance) {
    if (!gradients_match_jets_) return std::nullopt;
    if (gradient_slots_.empty()) gradient_slots_.resize(tape_.slot_count());
    const Gradient own = own_walk(p, tolerance, gradient_slots_);
    std::vector<glm::dvec3> found;
    if (ties_.empty()) {
        found.push_back(own.grad);
        return found;
    }
    search(own, gradient_slots_, [&found](const Walked<Gradient>& w) {
        if (w.realised) found.push_back(w.jet.grad);
    });
    return found;
}

}  // namespace imp
