// Fuzz target: a whole script run, as `imp run` and `imp check` do it (parse,
// evaluate, build the field), then the shape it ends with compiled to a tape and
// evaluated once by each point evaluator and over a box by intervals.

#include <cstddef>
#include <cstdint>

#include "fuzz/limits.hpp"
#include "fuzz/script_shape.hpp"
#include "tape/evaluators.hpp"
#include "tape/tape.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    imp::fuzz::set_fuzzing_limits();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // Odd first bytes run as `imp check` does: going on after errors.
    imp::ErrorMode mode = size > 0 && (data[0] & 1) ? imp::ErrorMode::KeepGoing : imp::ErrorMode::StopAtFirst;
    auto run = imp::fuzz::run_script(data, size, mode);
    const imp::Shape* shape = run->shape();
    if (!shape) return 0;

    imp::Tape tape = imp::Tape::compile(*shape->graph, shape->node);
    if (tape.empty()) return 0;
    glm::dvec3 p{0.25, -0.5, 0.75};
    (void)imp::PointEvaluator(tape).eval(p);
    (void)imp::GradientEvaluator(tape).eval(p);
    (void)imp::JetEvaluator(tape).eval(p);
    imp::IntervalEvaluator intervals(tape);
    (void)intervals.eval(glm::dvec3(-1.0), glm::dvec3(1.0));
    (void)tape.simplified(intervals.choices());
    return 0;
}
