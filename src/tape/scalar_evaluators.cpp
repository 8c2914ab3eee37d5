// The scalar evaluators: one tape walk over each scalar domain's arithmetic, in double.

#include <stdexcept>
#include <string>
#include <vector>

#include "field/real_arithmetic.hpp"
#include "tape/dual_arithmetic.hpp"
#include "tape/evaluators.hpp"
#include "tape/interval_arithmetic.hpp"
#include "tape/scalar_walk.hpp"

namespace imp {

namespace {

void require_instructions(const Tape& tape, const char* evaluator) {
    if (tape.empty()) throw std::invalid_argument(std::string(evaluator) + ": the tape is empty");
}

}  // namespace

PointEvaluator::PointEvaluator(const Tape& tape) : tape_(tape), slots_(tape.slot_count()) {
    require_instructions(tape, "PointEvaluator");
}

double PointEvaluator::eval(glm::dvec3 p) { return walk_scalar(tape_, slots_, RealArithmetic{p}); }

GradientEvaluator::GradientEvaluator(const Tape& tape) : tape_(tape), slots_(tape.slot_count()) {
    require_instructions(tape, "GradientEvaluator");
}

Gradient GradientEvaluator::eval(glm::dvec3 p) {
    return walk_scalar(tape_, slots_, DualArithmetic<Gradient>{p});
}

JetEvaluator::JetEvaluator(const Tape& tape) : tape_(tape), slots_(tape.slot_count()) {
    require_instructions(tape, "JetEvaluator");
}

Jet JetEvaluator::eval(glm::dvec3 p) { return walk_scalar(tape_, slots_, DualArithmetic<Jet>{p}); }

IntervalEvaluator::IntervalEvaluator(const Tape& tape)
    : tape_(tape), slots_(tape.slot_count()), choices_(tape.choice_count(), Choice::Both) {
    require_instructions(tape, "IntervalEvaluator");
}

Interval IntervalEvaluator::eval(glm::dvec3 lo, glm::dvec3 hi) {
    return walk_scalar(tape_, slots_, IntervalArithmetic{lo, hi, &choices_});
}

}  // namespace imp
