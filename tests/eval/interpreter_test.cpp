#include <gtest/gtest.h>

#include "eval/stack.hpp"
#include "eval_helpers.hpp"

namespace imp {
namespace {

using testing::errors_of;
using testing::eval;
using testing::output_of;
using testing::run;

TEST(Interpreter, BindingsAndLastValue) {
    EXPECT_EQ(run("a = 2\nb = a * 3\nb + 1"), "7");
    EXPECT_EQ(run("a = 2"), "(no value)");
    EXPECT_EQ(run("1; 2; a = 5"), "2");
}

TEST(Interpreter, FunctionsWithDefaultsAndNamedArguments) {
    EXPECT_EQ(run("fn f(a, b = a * 2, c = 1) = a + b + c\n[f(1), f(1, 5), f(1, c: 10), f(a: 2, b: 0)]"),
              "[4, 7, 13, 3]");
}

TEST(Interpreter, RecursionAndClosures) {
    EXPECT_EQ(run("fn fact(n) = if n <= 1 then 1 else n * fact(n - 1)\nfact(10)"), "3628800");
    // Mutual recursion: each function sees names bound after it.
    EXPECT_EQ(run("fn even(n) = if n == 0 then true else odd(n - 1)\n"
                  "fn odd(n) = if n == 0 then false else even(n - 1)\n[even(10), odd(7)]"),
              "[true, true]");
    // Functions are values.
    EXPECT_EQ(run("fn twice(f, v) = f(f(v))\nfn inc(v) = v + 1\ntwice(inc, 1) + twice(sqrt, 16)"), "5");
}

TEST(Interpreter, MethodSugarIsACall) {
    EXPECT_EQ(run("fn add(a, b) = a + b\n[2.add(3), [3, 4].length(), 9.sqrt().add(1)]"), "[5, 5, 4]");
}

TEST(Interpreter, VectorsAndIndexing) {
    EXPECT_EQ(eval("[1, 2, 3] + [10, 20, 30]"), "[11, 22, 33]");
    EXPECT_EQ(eval("[1, 2] * 3 - [1, 1]"), "[2, 5]");
    EXPECT_EQ(eval("2 * [1, 2] / 4"), "[0.5, 1]");
    EXPECT_EQ(eval("[[1, 2], [3, 4]][1][0]"), "3");
    EXPECT_EQ(eval("-[1, -2]"), "[-1, 2]");
}

TEST(Interpreter, IndexErrors) {
    EXPECT_EQ(eval("[1, 2][2]"), "error: index 2 is out of range for a vector of length 2");
    EXPECT_EQ(eval("[1, 2][-3]"), "error: index -3 is out of range for a vector of length 2 (-1 is the last item, -2 "
                                  "the first)");
    EXPECT_EQ(eval("[][-1]"), "error: index -1 is out of range for a vector of length 0");
    EXPECT_EQ(eval("[1, 2][0.5]"), "error: an index must be a whole number, got 0.5");
    EXPECT_EQ(eval("5[0]"), "error: only vectors can be indexed, this is a number");
}

TEST(Interpreter, BooleansShortCircuit) {
    EXPECT_EQ(eval("false && (1 / 0 > sqrt(\"no\"))"), "false");
    EXPECT_EQ(eval("true || sqrt(\"no\")"), "true");
    EXPECT_EQ(eval("!(1 < 2) || 2 >= 2"), "true");
    EXPECT_EQ(eval("1 && true"), "error: `&&` needs two bools, got number on the left");
}

TEST(Interpreter, IfNeedsABool) {
    EXPECT_EQ(eval("if 1 < 2 then \"yes\" else \"no\""), "yes");
    EXPECT_EQ(eval("if 1 then 2 else 3"), "error: the condition of `if` must be a bool, got number");
}

TEST(Interpreter, UnknownNamesSuggestTheNearest) {
    EXPECT_EQ(eval("sqr(4)"), "error: unknown name `sqr`; did you mean `sqrt`?");
    EXPECT_EQ(run("radius = 2\nradus * 2"), "error: unknown name `radus`; did you mean `radius`?");
    EXPECT_EQ(eval("qwertyuiop"), "error: unknown name `qwertyuiop`");
}

TEST(Interpreter, NamesUsedBeforeTheirDefinitionSayWhereItIs) {
    EXPECT_EQ(run("a = b + 1\nb = 2"),
              "error: `b` is used before it is defined: its definition at t.imp:2:1 comes later; "
              "move it above this use");
    // Through a function called too early, and for a function defined too late.
    EXPECT_EQ(run("fn f() = b\nc = f()\nb = 2"),
              "error: `b` is used before it is defined: its definition at t.imp:3:1 comes later; "
              "move it above this use");
    EXPECT_EQ(run("c = later()\nfn later() = 1"),
              "error: `later` is used before it is defined: its definition at t.imp:2:4 comes later; "
              "move it above this use");
    EXPECT_EQ(run("a = a + 1"),
              "error: `a` is used in its own definition; a binding can use only names defined before it");
    EXPECT_EQ(run("fn g() = a\na = g()"),
              "error: `a` is used in its own definition; a binding can use only names defined before it");
    // A file that ran to its end defines nothing later: a name it lacks is unknown.
    std::ostringstream out;
    Interpreter in({&out});
    RunResult file = in.run_source("t.imp", "fn f() = missing\nb = 1");
    ASSERT_TRUE(file.ok());
    EXPECT_EQ(in.evaluate(file.module, "<expr>", "f()").errors.at(0).message, "unknown name `missing`");
}

TEST(Interpreter, NamesOtherToolsUseGiveImpsName) {
    EXPECT_EQ(eval("sphere(1).translate(1, 0, 0)"), "error: unknown name `translate`; imp calls it `move`");
    EXPECT_EQ(eval("cube(1)"), "error: unknown name `cube`; imp calls it `box`");
    // Defined in the file, the name is used like any other.
    EXPECT_EQ(run("fn translate(s, d) = d\ntranslate(1, 2)"), "2");
}

TEST(Interpreter, BindingsThatHideABuiltinWarnAndTheScriptRuns) {
    std::ostringstream out;
    Interpreter in({&out});
    RunResult r = in.run_source("t.imp", "x = 3\nfn move(a) = a\nfn f(y) = y\nv = move(f(x))\nv");
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(display_value(*r.value), "3");
    // Parameters (`y` above) shadow freely: only file-level bindings warn.
    ASSERT_EQ(r.warnings.size(), 2u);
    EXPECT_EQ(r.warnings[0].severity, Severity::Warning);
    EXPECT_EQ(r.warnings[0].span.begin, 0u);
    EXPECT_EQ(r.warnings[0].message,
              "`x` hides the coordinate field `x`: from here on `x` means this binding, not the x "
              "coordinate; choose another name to keep the coordinate");
    EXPECT_EQ(r.warnings[1].span.begin, 9u);
    EXPECT_EQ(r.warnings[1].message,
              "`move` hides the builtin function `move`: from here on `move` means this binding; choose "
              "another name to keep the builtin");
    EXPECT_TRUE(in.run_source("u.imp", "pi2 = 2 * pi").warnings.empty());
}

TEST(Interpreter, DuplicateBindingIsAnError) {
    EXPECT_EQ(run("a = 1\na = 2"), "error: `a` is already defined; a name can be bound only once in a file");
    EXPECT_EQ(run("fn f() = 1\nf = 2"), "error: `f` is already defined; a name can be bound only once in a file");
    // Parameters are their own scope, and files may shadow builtins.
    EXPECT_EQ(run("a = 1\nfn f(a) = a * 2\nf(5)"), "10");
    EXPECT_EQ(run("x = 3\nx"), "3");
}

TEST(Interpreter, CallErrors) {
    EXPECT_EQ(run("fn f(a, b) = a\nf(1, 2, 3)"), "error: `f` takes 2 arguments, got 3");
    EXPECT_EQ(run("fn f(a, b = 1) = a\nf(1, 2, 3)"), "error: `f` takes at most 2 arguments, got 3");
    EXPECT_EQ(run("fn f(a, b) = a\nf(1)"), "error: `f` needs an argument for `b`");
    EXPECT_EQ(run("fn f(alpha) = 1\nf(alpa: 1)"), "error: `f` has no parameter `alpa`; did you mean `alpha`?");
    EXPECT_EQ(run("fn f(a) = 1\nf(1, a: 2)"), "error: argument `a` is given twice (by position and by name)");
    EXPECT_EQ(run("v = 3\nv(1)"), "error: `v` is a number, not a function; only functions can be called");
}

TEST(Interpreter, RecursionLimitIsAClearError) {
    std::string text = "fn down(n) = down(n + 1)\ndown(0)";
    std::string message;
    // On a large stack (as the command line runs it) the call limit is what stops it.
    run_with_large_stack([&] {
        message = run(text);
        return 0;
    });
    EXPECT_EQ(message, "error: too much recursion: more than 10000 nested calls");
}

TEST(Interpreter, RecursionErrorListsAFewCallsOnly) {
    std::string rendered;
    run_with_large_stack([&] {
        rendered = errors_of("fn down(n) = down(n + 1)\ndown(0)");
        return 0;
    });
    EXPECT_NE(rendered.find("t.imp:1:14: error: too much recursion"), std::string::npos);
    EXPECT_NE(rendered.find("t.imp:1:14: note: in `down`, called here"), std::string::npos);
    EXPECT_NE(rendered.find("t.imp:2:1: note: in `down`, called here"), std::string::npos);
    EXPECT_NE(rendered.find("imp: note: ... and 9996 more calls"), std::string::npos);
    EXPECT_LT(rendered.size(), 1000u);
}

TEST(Interpreter, SmallStacksStopCleanly) {
    // With a low call limit lifted, the stack guard is what stops deep recursion.
    std::ostringstream out;
    InterpreterOptions options;
    options.out = &out;
    options.max_call_depth = 100000000;
    Interpreter in(options);
    RunResult r = in.run_source("t.imp", "fn down(n) = 1 + down(n + 1)\ndown(0)");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.errors[0].message.find("more stack than is available"), std::string::npos);
}

TEST(Interpreter, PrintAndAssert) {
    EXPECT_EQ(output_of("print(\"r =\", 2, [1, 2], true)\nprint()"), "r = 2 [1, 2] true\n\n");
    EXPECT_EQ(run("assert(1 < 2)\nassert(false, \"radius must be positive\")"),
              "error: assertion failed: radius must be positive");
    EXPECT_EQ(run("assert(1 > 2)"), "error: assertion failed");
    EXPECT_EQ(run("assert(1)"), "error: `assert` expects a bool for `condition`, got number");
    EXPECT_EQ(run("print(1)"), "nil");
}

TEST(Interpreter, StopsAtTheFirstRuntimeErrorWhenRunning) {
    EXPECT_EQ(output_of("print(1)\nq = nope\nprint(2)"), "1\n");
}

TEST(Interpreter, KeepGoingReportsEveryErrorWithoutCascades) {
    std::string errors = errors_of("a = nope\nb = a + 1\nc = [1] * [2]\nd = sqrtt(2)\n", ErrorMode::KeepGoing);
    EXPECT_NE(errors.find("t.imp:1:5: error: unknown name `nope`"), std::string::npos);
    EXPECT_EQ(errors.find("t.imp:2:"), std::string::npos);   // `a` failed: no second report
    EXPECT_NE(errors.find("t.imp:3:9: error: `*` cannot multiply two vectors"), std::string::npos);
    EXPECT_NE(errors.find("t.imp:4:5: error: unknown name `sqrtt`; did you mean `sqrt`?"), std::string::npos);
}

TEST(Interpreter, SyntaxErrorsPreventRunning) {
    EXPECT_EQ(output_of("print(1)\na = (\n"), "");
}

TEST(Interpreter, InvalidTextIsReported) {
    EXPECT_EQ(run("a = \"caf\xE9\""), "error: invalid UTF-8 (byte 0xe9); imp source must be UTF-8 text");
    EXPECT_EQ(run(std::string("\x7f" "ELF\0\0", 6)),
              "error: NUL byte in source; this looks like a binary file, not an imp script");
    EXPECT_EQ(run(""), "(no value)");
}

TEST(Interpreter, EvaluateInAFileScopeAndLookup) {
    std::ostringstream out;
    Interpreter in({&out});
    RunResult r = in.run_source("t.imp", "r = 2\nfn area(s) = pi * s * s\n");
    ASSERT_TRUE(r.ok());
    EvalResult e = in.evaluate(r.module, "<expr>", "area(r) / pi");
    ASSERT_TRUE(e.ok());
    EXPECT_EQ(display_value(*e.value), "4");
    ASSERT_NE(in.lookup(r.module, "r"), nullptr);
    EXPECT_EQ(in.lookup(r.module, "r")->as_number(), 2.0);
    EXPECT_EQ(in.lookup(r.module, "nothing"), nullptr);
    EXPECT_EQ(in.lookup(r.module, "sqrt"), nullptr);   // builtins are not the file's bindings
    EXPECT_EQ(in.binding_names(r.module), (std::vector<std::string>{"r", "area"}));
    EvalResult bad = in.evaluate(r.module, "<expr>", "area(");
    EXPECT_FALSE(bad.ok());
    EXPECT_TRUE(bad.incomplete);
}

TEST(Interpreter, KeepGoingRunsPassEachDiagnosticOnAsItsStatementEnds) {
    // `imp check` prints each error while the script goes on: the first arrives
    // before the statement after it has run.
    std::ostringstream out;
    std::vector<std::pair<std::string, std::string>> seen;   // message, output printed by then
    InterpreterOptions options;
    options.out = &out;
    options.on_diagnostic = [&](const Diagnostic& d) { seen.emplace_back(d.message, out.str()); };
    Interpreter in(options);
    RunResult r = in.run_source("t.imp", "a = nope\nprint(\"after\")\nsqrt = 2\nb = nada\n", ErrorMode::KeepGoing);
    ASSERT_EQ(r.errors.size(), 2u);
    ASSERT_EQ(r.warnings.size(), 1u);
    ASSERT_EQ(seen.size(), 3u);
    EXPECT_EQ(seen[0].first, r.errors[0].message);
    EXPECT_EQ(seen[0].second, "");
    EXPECT_EQ(seen[1].first, r.warnings[0].message);
    EXPECT_EQ(seen[1].second, "after\n");
    EXPECT_EQ(seen[2].first, r.errors[1].message);
}

TEST(Interpreter, FieldsBuildOneSharedGraph) {
    std::ostringstream out;
    Interpreter in({&out});
    RunResult r = in.run_source("t.imp", "f = sqrt(x*x + y*y + z*z) - 1\ng = length([x, y, z]) - 1\nf");
    ASSERT_TRUE(r.ok());
    const Field& f = r.value->as_field();
    EXPECT_EQ(f.graph, in.graph());
    // The same expression written two ways is the same node.
    EXPECT_EQ(in.lookup(r.module, "g")->as_field().node, f.node);
    EXPECT_EQ(in.graph()->count_reachable(f.node), 11u);
}

TEST(Interpreter, ErrorsNeverEscapeAsExceptions) {
    for (const char* text : {"(", "[1, 2", "\"", "fn", "a =", ")))", "quadric[1, 2]", "if", "1 +", "f(k: )"}) {
        EXPECT_NO_THROW(run(text)) << text;
        EXPECT_EQ(run(text).substr(0, 7), "error: ") << text;
    }
}

}  // namespace
}  // namespace imp
