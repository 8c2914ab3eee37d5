// The interpreter's limits: steps of evaluation, the memory values hold, the nesting
// of vectors, and suggestions whose cost does not grow with the number of names.

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "eval/interpreter.hpp"
#include "eval/stack.hpp"
#include "base/memory_budget.hpp"
#include "source/suggest.hpp"

namespace imp {
namespace {

struct Outcome {
    RunResult result;
    std::string rendered;
    std::string printed;
};

Outcome run_with(InterpreterOptions options, const std::string& text, ErrorMode mode = ErrorMode::StopAtFirst) {
    std::ostringstream out;
    options.out = &out;
    Outcome outcome;
    run_with_large_stack([&] {
        Interpreter in(options);
        outcome.result = in.run_source("t.imp", text, mode);
        std::ostringstream rendered;
        in.render(rendered, outcome.result.errors);
        outcome.rendered = rendered.str();
        return 0;
    });
    outcome.printed = out.str();
    return outcome;
}

constexpr const char* kDoubleRecursion =
    "fn f(n) = if n == 0 then 0 else f(n - 1) + f(n - 1)\n"
    "print(f(60))\n";

TEST(Limits, RunawayRecursionStopsAfterTheStepBudget) {
    InterpreterOptions options;
    options.max_steps = 100000;
    Outcome o = run_with(options, kDoubleRecursion);
    ASSERT_EQ(o.result.errors.size(), 1u);
    EXPECT_EQ(o.result.errors[0].message,
              "evaluation stopped after 100000 steps: the script may loop for ever through recursion "
              "(raise the limit with --max-steps or IMP_MAX_STEPS)");
    EXPECT_NE(o.rendered.find("t.imp:1:"), std::string::npos);
    EXPECT_NE(o.rendered.find("t.imp:2:7: note: in `f`, called here"), std::string::npos);
}

TEST(Limits, TheDefaultStepBudgetStopsDoubleRecursion) {
    Outcome o = run_with({}, kDoubleRecursion);
    ASSERT_EQ(o.result.errors.size(), 1u);
    EXPECT_NE(o.result.errors[0].message.find("evaluation stopped after 30000000 steps"), std::string::npos);
}

TEST(Limits, EnoughStepsLetTheScriptFinish) {
    InterpreterOptions options;
    options.max_steps = 100000;
    Outcome o = run_with(options, "fn f(n) = if n == 0 then 0 else f(n - 1) + f(n - 1)\nf(10)");
    EXPECT_TRUE(o.result.ok()) << o.rendered;
}

TEST(Limits, CheckStopsAtTheFirstExhaustedBudget) {
    InterpreterOptions options;
    options.max_steps = 1000;
    Outcome o = run_with(options, std::string(kDoubleRecursion) + "a = f(60)\nb = f(60)\n", ErrorMode::KeepGoing);
    EXPECT_EQ(o.result.errors.size(), 1u) << o.rendered;
}

TEST(Limits, RecursionDepthIsBounded) {
    Outcome o = run_with({}, "fn f(n) = f(n + 1)\nf(0)\n");
    ASSERT_EQ(o.result.errors.size(), 1u);
    EXPECT_EQ(o.result.errors[0].message, "too much recursion: more than 10000 nested calls");
}

TEST(Limits, DoublingAStringStopsAtTheMemoryBudgetWhereItGrows) {
    InterpreterOptions options;
    options.max_memory = 1000000;
    const std::size_t before = memory_in_use();
    Outcome o = run_with(options, "fn d(s, n) = if n == 0 then s else d(s + s, n - 1)\nd(\"a\", 33)\n");
    ASSERT_EQ(o.result.errors.size(), 1u);
    EXPECT_EQ(o.result.errors[0].message.find("out of memory budget: the script holds "), 0u)
        << o.result.errors[0].message;
    EXPECT_NE(o.result.errors[0].message.find("more, past the limit of 1 MB"), std::string::npos);
    EXPECT_NE(o.rendered.find("t.imp:1:38: error"), std::string::npos) << o.rendered;   // at `s + s`
    // Everything the run held is given back once the interpreter is gone.
    EXPECT_EQ(memory_in_use(), before);
}

TEST(Limits, VectorsCountTowardsTheMemoryBudget) {
    // 300 vectors of 100 items each, alive at once, from a short script: the values
    // (about 1 MB) pass a budget that the script's syntax fits in many times over.
    std::string items, calls;
    for (int i = 0; i < 100; ++i) items += (i ? ", " : "") + std::to_string(i);
    for (int i = 0; i < 300; ++i) calls += i ? ", v()" : "v()";
    const std::string text = "fn v() = [" + items + "]\nw = [" + calls + "]\n";
    InterpreterOptions options;
    options.max_memory = 500000;
    Outcome o = run_with(options, text);
    ASSERT_EQ(o.result.errors.size(), 1u);
    EXPECT_NE(o.rendered.find("t.imp:1:10: error: out of memory budget"), std::string::npos) << o.rendered;
    EXPECT_NE(o.rendered.find("note: in `v`, called here"), std::string::npos) << o.rendered;
    options.max_memory = 3000000;
    EXPECT_TRUE(run_with(options, text).result.ok());
}

TEST(Limits, ALongLiteralIsStoppedByTheBudgetWhileItIsRead) {
    // The tokens and the syntax tree count too: a literal of 5000 items stops part of
    // the way along its line, before the script runs.
    std::string items;
    for (int i = 0; i < 5000; ++i) items += (i ? ", " : "") + std::to_string(i);
    const std::size_t before = memory_in_use();
    InterpreterOptions options;
    options.max_memory = 100000;
    Outcome o = run_with(options, "print(\"never\")\nv = [" + items + "]\n");
    ASSERT_EQ(o.result.errors.size(), 1u);
    EXPECT_EQ(o.rendered.find("t.imp:2:"), 0u) << o.rendered.substr(0, 300);
    EXPECT_NE(o.rendered.find("error: out of memory budget"), std::string::npos) << o.rendered.substr(0, 300);
    EXPECT_EQ(o.rendered.find("t.imp:2:5:"), std::string::npos) << "stopped at the start of the literal";
    EXPECT_EQ(o.printed, "") << "a script that could not be read is not run";
    EXPECT_EQ(memory_in_use(), before);
    options.max_memory = 3000000;
    EXPECT_TRUE(run_with(options, "v = [" + items + "]\n").result.ok());
}

TEST(Limits, StringsAndVectorsChargeWhatTheyHoldWhileTheyLive) {
    const std::size_t before = memory_in_use();
    {
        Value s = Value::string(std::string(1000, 'x'));
        EXPECT_GE(memory_in_use(), before + 1000);
        Value v = Value::vector(std::vector<Value>(100, s));
        EXPECT_GE(memory_in_use(), before + 1000 + 100 * sizeof(Value));
    }
    EXPECT_EQ(memory_in_use(), before);
}

TEST(Limits, VectorsNestOnlySoDeep) {
    std::string text = "v0 = 1\n";
    for (int i = 1; i <= 10001; ++i) text += "v" + std::to_string(i) + " = [v" + std::to_string(i - 1) + "]\n";
    Outcome o = run_with({}, text);
    ASSERT_EQ(o.result.errors.size(), 1u);
    EXPECT_NE(o.rendered.find("t.imp:10002:10: error: vectors nest more than 10000 deep here"), std::string::npos)
        << o.rendered.substr(0, 300);
}

TEST(Limits, DeeplyNestedVectorsPrintInLinearTime) {
    Value v = Value::number(1);
    for (std::uint32_t i = 0; i < kMaxVectorNesting; ++i) v = Value::vector({v});
    std::string text = format_value(v);
    EXPECT_EQ(text.size(), 2 * kMaxVectorNesting + 1);
    EXPECT_EQ(text.substr(kMaxVectorNesting - 1, 3), "[1]");
    EXPECT_THROW(Value::vector({v}), LimitExceeded);
    // Freeing it, level by level, stays within the stack too.
}

TEST(Limits, UnknownNamesCostABoundedNumberOfComparisonsEach) {
    // Every line fails, and each failure adds a (poisoned) binding that later
    // suggestions could compare with: scanning them all would make this quadratic.
    constexpr int kLines = 20000;
    std::string text;
    for (int i = 0; i < kLines; ++i) text += "a" + std::to_string(i) + " = b" + std::to_string(i) + "\n";
    text += "z = a19998x\n";
    const std::size_t before = edit_distance_count();
    Outcome o = run_with({}, text, ErrorMode::KeepGoing);
    const std::size_t comparisons = edit_distance_count() - before;
    EXPECT_EQ(o.result.errors.size(), static_cast<std::size_t>(kLines + 1));
    EXPECT_LT(comparisons, kLines * 400u);
    EXPECT_EQ(o.result.errors.back().message, "unknown name `a19998x`; did you mean `a19998`?");
}

TEST(Limits, AVeryLongUnknownNameIsNotComparedAndIsShownShort) {
    const std::size_t before = edit_distance_count();
    Outcome o = run_with({}, "a = " + std::string(1000000, 'q') + "\n");
    EXPECT_EQ(edit_distance_count(), before);
    ASSERT_EQ(o.result.errors.size(), 1u);
    EXPECT_EQ(o.result.errors[0].message, "unknown name `" + std::string(kMaxSuggestedLength, 'q') +
                                              "...` (1000000 characters)");
}

TEST(Limits, ManyNamedArgumentsAndParametersBindInOrder) {
    constexpr int kParams = 20000;
    std::string params, args;
    for (int i = 0; i < kParams; ++i) {
        params += (i ? ", p" : "p") + std::to_string(i);
        args += (i ? ", p" : "p") + std::to_string(i) + ": " + std::to_string(i);
    }
    Outcome o = run_with({}, "fn f(" + params + ") = p0 + p" + std::to_string(kParams - 1) + "\nf(" + args + ")\n");
    ASSERT_TRUE(o.result.ok()) << o.rendered.substr(0, 300);
    EXPECT_EQ(o.result.value->as_number(), kParams - 1);
}

}  // namespace
}  // namespace imp
