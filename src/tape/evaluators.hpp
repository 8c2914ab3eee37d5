#pragma once
// The evaluators of a Tape: each is the tape walk (walk.hpp) over one domain's
// arithmetic. Each owns its scratch memory, so use one per thread.
//   PointEvaluator     value at a point, in double (queries)
//   GradientEvaluator  value and exact gradient by forward-mode AD, in double (normals,
//                      root refinement): a Jet without the Hessian, about half the cost
//   JetEvaluator       value, exact gradient and Hessian by forward-mode AD (queries,
//                      normals, curvature)
//   BranchJetEvaluator the jet, which min, max and abs are tied at the point, and the
//                      jets with those branches taken the other ways (creases)
//   IntervalEvaluator  a conservative range of f over a box (bounds, pruning), and which
//                      min/max branches the box decides (for Tape::simplified)
//   BatchEvaluator     values at many points in float, structure of arrays (meshing)
//   BatchGradientEvaluator  values and gradients at many points in float, structure of
//                      arrays (placing mesh vertices and their normals)
//   BatchJetEvaluator  values, gradients and Hessians at many points in double (curvature
//                      at mesh vertices: the same numbers as the JetEvaluator's queries)
//
// An evaluator keeps a reference to its tape: the tape must outlive it (constructing
// one from a temporary tape does not compile). Constructing one from an empty tape
// throws std::invalid_argument.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "tape/branch_arithmetic.hpp"
#include "tape/domain_values.hpp"
#include "tape/lane_inputs.hpp"
#include "tape/tape.hpp"

namespace imp {

class PointEvaluator {
public:
    explicit PointEvaluator(const Tape& tape);
    explicit PointEvaluator(const Tape&&) = delete;
    // Agrees exactly with imp::apply_op, op by op (NaN where the field is undefined).
    double eval(glm::dvec3 p);

private:
    const Tape& tape_;
    std::vector<double> slots_;
};

class GradientEvaluator {
public:
    explicit GradientEvaluator(const Tape& tape);
    explicit GradientEvaluator(const Tape&&) = delete;
    Gradient eval(glm::dvec3 p);

private:
    const Tape& tape_;
    std::vector<Gradient> slots_;
};

class JetEvaluator {
public:
    explicit JetEvaluator(const Tape& tape);
    explicit JetEvaluator(const Tape&&) = delete;
    Jet eval(glm::dvec3 p);

private:
    const Tape& tape_;
    std::vector<Jet> slots_;
};

// The jet evaluator's walk, telling also where the field may have a kink at a point:
// which of its min, max and abs are tied there (branch_ties.hpp, numbered by ordinal
// as branch_arithmetic.hpp does), and the jets of the field with those branches taken
// the other ways. At a crease of a CSG shape these are the jets of the surfaces that
// meet there.
class BranchJetEvaluator {
public:
    // branch_jets flips at most the first kMaxTies ties and walks the tape at most
    // kMaxWalks times: where more ops than that tie it finds the sides reached first.
    static constexpr std::size_t kMaxTies = 16;
    static constexpr std::size_t kMaxWalks = 256;

    explicit BranchJetEvaluator(const Tape& tape);
    explicit BranchJetEvaluator(const Tape&&) = delete;
    // The jet evaluator's jet at p, bit for bit, recording which ops tie within
    // `tolerance` (a distance).
    Jet eval(glm::dvec3 p, double tolerance);
    // The ordinals of the ops tied at the last eval's point, in tape order.
    const std::vector<std::uint32_t>& ties() const { return ties_; }
    // The distinct jets of the sides that meet at the last eval's point: for each way
    // its tied branches may go (each taking the operand the values chose there, or the
    // other), the field's jet, kept where some neighbourhood of the
    // point takes all of those branches together (common_direction.hpp, treating the
    // ties as exact). Only ties the result depends on count: one under a branch that
    // no later op takes neither splits a side nor rules one out. A search from the
    // field's own choices, flipping one such tie at a time; the field's own side first
    // if it is one.
    std::vector<Jet> branch_jets();

    // The gradients of the sides branch_jets would find after eval(p, tolerance), bit
    // for bit, each realised choice's (repeats kept), from walks that skip the Hessians:
    // a cheaper first look at whether p may lie on a crease at all. None where the
    // tape holds an op whose gradient walk may choose otherwise (pow). Afterwards the
    // evaluator must be given eval() before branch_jets().
    std::optional<std::vector<glm::dvec3>> side_gradients(glm::dvec3 p, double tolerance);

private:
    template <class D>
    struct Walked;
    // The field's own walk at p, recording its ties.
    template <class D>
    D own_walk(glm::dvec3 p, double tolerance, std::vector<D>& slots);
    template <class D>
    Walked<D> walk_with(std::uint32_t flips, std::vector<D>& slots);
    // The walk just made, whose branches taken_ holds, with what it depends on.
    template <class D>
    Walked<D> walked(const D& jet);
    // From the own walk (its result `own`), each choice once, breadth first: keep(w)
    // for each walked choice.
    template <class D, class Keep>
    void search(const D& own, std::vector<D>& slots, Keep&& keep);

    const Tape& tape_;
    std::vector<Jet> slots_;
    std::vector<Gradient> gradient_slots_;        // made when side_gradients is first asked
    bool gradients_match_jets_ = true;            // no pow
    std::vector<std::uint32_t> branch_ordinal_;   // per instruction: its ordinal, if it branches
    std::size_t branch_ops_ = 0;                  // min, max and abs instructions
    glm::dvec3 point_{0.0};
    Jet jet_;
    std::vector<std::uint32_t> ties_;
    std::vector<std::uint8_t> own_first_;   // per tie: whether the field's own walk took a
    // The search's scratch: choices by ordinal, what a walk took, the slots it needs.
    std::vector<std::uint8_t> forced_;
    BranchesTaken taken_;
    bool taken_is_own_ = false;   // taken_ is the field's own walk's
    std::vector<std::uint8_t> needed_;
    std::vector<std::uint8_t> live_;   // by ordinal
    std::vector<glm::dvec3> regions_;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> frontier_;   // flips, live ties
    std::vector<std::uint32_t> seen_;                                   // the choices made
};

class IntervalEvaluator {
public:
    explicit IntervalEvaluator(const Tape& tape);
    explicit IntervalEvaluator(const Tape&&) = delete;
    // A conservative enclosure of f over the box [lo, hi]: at every point of the box
    // where the field is defined (no instruction yields NaN), the point evaluator's
    // value lies in it. Bounds are never NaN; where an op is undefined over the whole
    // operand range the result widens to [-inf, inf]. Partly undefined ops (sqrt, log,
    // asin, acos, pow of a partly negative range) enclose the defined part only. A box
    // with lo > hi (or NaN corners) on some axis gives [-inf, inf].
    Interval eval(glm::dvec3 lo, glm::dvec3 hi);

    // After eval: for each min/max instruction in tape order, which operand the box
    // proved to be the result everywhere in it. Feed to Tape::simplified.
    const std::vector<Choice>& choices() const { return choices_; }

private:
    const Tape& tape_;
    std::vector<Interval> slots_;
    std::vector<Choice> choices_;
};

class BatchEvaluator {
public:
    static constexpr std::size_t kBatch = 256;
    explicit BatchEvaluator(const Tape& tape);
    explicit BatchEvaluator(const Tape&&) = delete;
    // out[i] = f(xs[i], ys[i], zs[i]) for i < n; any n (processed kBatch at a time).
    void eval(const float* xs, const float* ys, const float* zs, std::size_t n, float* out);

private:
    const Tape& tape_;
    std::vector<float> slots_;   // slot_count() * kBatch, slot-major
    LaneInputs<float, kBatch> inputs_;
};

// The gradient evaluator's rules (including its choices where an op is not
// differentiable), run in float over lanes like the batch evaluator's.
class BatchGradientEvaluator {
public:
    static constexpr std::size_t kBatch = 64;
    explicit BatchGradientEvaluator(const Tape& tape);
    explicit BatchGradientEvaluator(const Tape&&) = delete;
    // For i < n: value[i] = f(p_i) and (gx, gy, gz)[i] = grad f(p_i), p_i = (xs, ys,
    // zs)[i]; any n (processed kBatch at a time).
    void eval(const float* xs, const float* ys, const float* zs, std::size_t n, float* value,
              float* gx, float* gy, float* gz);

private:
    const Tape& tape_;
    std::vector<float> slots_;   // per slot: value, d/dx, d/dy, d/dz rows of kBatch lanes
    LaneInputs<float, kBatch> inputs_;
};

// The jet evaluator's rules in double over lanes, with the batch gradient evaluator's
// convention that an exactly zero derivative stays zero through an infinite slope.
// Points come in float, as mesh vertices are stored.
class BatchJetEvaluator {
public:
    static constexpr std::size_t kBatch = 32;
    explicit BatchJetEvaluator(const Tape& tape);
    explicit BatchJetEvaluator(const Tape&&) = delete;
    // out[i] = the jet of f at (xs, ys, zs)[i], for i < n (processed kBatch at a time).
    void eval(const float* xs, const float* ys, const float* zs, std::size_t n, Jet* out);
    // The same jets, and tied[i] = 1 where some min, max or abs is tied at point i
    // within tolerance[i] (branch_ties.hpp), else 0: lanes to hand to a
    // BranchJetEvaluator, which decides in its own arithmetic.
    void eval(const float* xs, const float* ys, const float* zs, std::size_t n, Jet* out,
              const double* tolerance, std::uint8_t* tied);

private:
    const Tape& tape_;
    std::vector<double> slots_;   // per slot: value, 3 partials, 6 Hessian entries, of kBatch lanes
    LaneInputs<double, kBatch> inputs_;
};

}  // namespace imp
