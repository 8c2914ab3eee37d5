// `let ... in`: local bindings, their lexical scope, and the warning when a local
// binding (of `let` or of a comprehension's `for`) shadows an outer name.

#include <gtest/gtest.h>

#include "eval_helpers.hpp"

namespace imp {
namespace {

using testing::eval;
using testing::run;

// The warnings of a script, rendered (no colour), and whether it ran cleanly.
std::string warnings_of(const std::string& text) {
    std::ostringstream out, err;
    Interpreter in({&out});
    RunResult r = in.run_source("t.imp", text);
    EXPECT_TRUE(r.ok()) << (r.errors.empty() ? "" : r.errors.front().message);
    in.render(err, r.warnings);
    return err.str();
}

TEST(Let, BindsInOrderForItsBody) {
    EXPECT_EQ(eval("let a = 2 in a * a"), "4");
    EXPECT_EQ(eval("let a = 2, b = a + 1 in [a, b]"), "[2, 3]");
    EXPECT_EQ(eval("let a = 1 in let b = a + 1 in a + b"), "3");
    EXPECT_EQ(eval("let s = sphere(1) in s | s.move(1, 0, 0)"), "union shape, 19 nodes, bounds [[-1, -1, -1], [2, 1, 1]]");
}

TEST(Let, ScopeIsLexical) {
    // The names end with the body.
    EXPECT_EQ(run("v = let a = 1 in a\na"), "error: unknown name `a`");
    // A function sees its own file's names and its parameters, not the caller's `let`.
    EXPECT_EQ(run("fn f() = a\nlet a = 1 in f()"), "error: unknown name `a`");
    EXPECT_EQ(run("fn f(r) = let d = 2 * r in d + r\nf(3)"), "9");
    // An inner binding shadows an outer one only inside its body.
    EXPECT_EQ(run("r = 1\nv = let r = 5 in r\n[v, r]"), "[5, 1]");
    EXPECT_EQ(run("[let k = i * 2 in k for i in range(3)]"), "[0, 2, 4]");
}

TEST(Let, ErrorsInsideNameTheirPlace) {
    EXPECT_EQ(eval("let a = 1 in b"), "error: unknown name `b`");
    EXPECT_EQ(eval("let radius = 1 in radus"), "error: unknown name `radus`; did you mean `radius`?");
    EXPECT_EQ(eval("let a = sqrt(\"x\") in a"), "error: `sqrt` expects a number, field or vector of numbers for `v`, got string");
}

TEST(Shadowing, ALocalBindingThatHidesAnOuterNameWarns) {
    EXPECT_EQ(warnings_of("r = 1\nv = let r = 2 in r\n"),
              "t.imp:2:9: warning: `r` shadows the outer `r` inside this `let`: there `r` means this binding; choose "
              "another name to use both\n"
              " 2 | v = let r = 2 in r\n"
              "   |         ^\n"
              "t.imp:1:1: note: the outer `r` is defined here\n"
              " 1 | r = 1\n"
              "   | ^\n");
    EXPECT_EQ(warnings_of("fn f(n) = [n for n in range(n)]\nv = f(2)\n"),
              "t.imp:1:18: warning: `n` shadows the outer `n` inside this `for`: there `n` means the loop variable; "
              "choose another name to use both\n"
              " 1 | fn f(n) = [n for n in range(n)]\n"
              "   |                  ^\n"
              "t.imp:1:6: note: the outer `n` is defined here\n"
              " 1 | fn f(n) = [n for n in range(n)]\n"
              "   |      ^\n");
}

TEST(Shadowing, HidingABuiltinWarnsToo) {
    EXPECT_EQ(warnings_of("v = [x * 2 for x in range(2)]\n"),
              "t.imp:1:16: warning: `x` hides the coordinate field `x` inside this `for`: there `x` means the loop "
              "variable, not the x coordinate; choose another name to keep the coordinate\n"
              " 1 | v = [x * 2 for x in range(2)]\n"
              "   |                ^\n");
    EXPECT_EQ(warnings_of("v = let len = 3 in len\n"),
              "t.imp:1:9: warning: `len` hides the builtin function `len` inside this `let`: there `len` means this "
              "binding; choose another name to keep the builtin\n"
              " 1 | v = let len = 3 in len\n"
              "   |         ^~~\n");
}

TEST(Shadowing, EachPlaceWarnsOncePerRun) {
    // Called three times, the `let` inside warns once; fresh names warn not at all.
    std::string w = warnings_of("k = 1\nfn f(i) = let k = i in k\nv = [f(j) for j in range(3)]\n");
    EXPECT_EQ(std::count(w.begin(), w.end(), '^'), 2);   // the warning's and its note's
    EXPECT_EQ(warnings_of("fn f(i) = let j = i in j\nv = [f(m) for m in range(3)]\n"), "");
}

}  // namespace
}  // namespace imp
