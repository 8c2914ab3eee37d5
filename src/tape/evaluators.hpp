#pragma once
// The evaluators of a Tape: each is the tape walk (walk.hpp) over one domain's
// arithmetic. Each owns its scratch memory, so use one per thread.
//   PointEvaluator     value at a point, in double (queries)
//   GradientEvaluator  value and exact gradient by forward-mode AD, in double (normals,
//                      root refinement): a Jet without the Hessian, about half the cost
//   JetEvaluator       value, exact gradient and Hessian by forward-mode AD (queries,
//                      normals, curvature)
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
#include <vector>

#include <glm/glm.hpp>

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

private:
    const Tape& tape_;
    std::vector<double> slots_;   // per slot: value, 3 partials, 6 Hessian entries, of kBatch lanes
    LaneInputs<double, kBatch> inputs_;
};

}  // namespace imp
