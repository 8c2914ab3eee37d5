#pragma once
// The evaluators of a Tape. Each owns its scratch memory, so use one per thread.
//   PointEvaluator     value at a point, in double (queries)
//   JetEvaluator       value, exact gradient and Hessian by forward-mode AD (queries,
//                      normals, curvature)
//   IntervalEvaluator  a conservative range of f over a box (bounds, pruning)
//   BatchEvaluator     values at many points in float, structure of arrays (meshing)

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "tape/tape.hpp"

namespace imp {

class PointEvaluator {
public:
    explicit PointEvaluator(const Tape& tape);
    double value(glm::dvec3 p);

private:
    const Tape& tape_;
    std::vector<double> slots_;
};

// A second-order jet: f, grad f and the (symmetric) Hessian of f at a point.
struct Jet {
    double value = 0.0;
    glm::dvec3 grad{0.0};
    glm::dmat3 hess{0.0};
};

class JetEvaluator {
public:
    explicit JetEvaluator(const Tape& tape);
    Jet eval(glm::dvec3 p);

private:
    const Tape& tape_;
    std::vector<Jet> slots_;
};

struct Interval {
    double lo = 0.0;
    double hi = 0.0;
};

class IntervalEvaluator {
public:
    explicit IntervalEvaluator(const Tape& tape);
    // A conservative enclosure of f over the box [lo, hi].
    Interval eval(glm::dvec3 lo, glm::dvec3 hi);

private:
    const Tape& tape_;
    std::vector<Interval> slots_;
};

class BatchEvaluator {
public:
    static constexpr std::size_t kBatch = 256;
    explicit BatchEvaluator(const Tape& tape);
    // out[i] = f(xs[i], ys[i], zs[i]) for i < n; any n (processed kBatch at a time).
    void eval(const float* xs, const float* ys, const float* zs, float* out, std::size_t n);

private:
    const Tape& tape_;
    std::vector<float> slots_;   // slot_count() * kBatch, slot-major
};

}  // namespace imp
