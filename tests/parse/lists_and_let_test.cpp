// Comprehensions, `let ... in` and `++` in the parser.

#include <gtest/gtest.h>

#include "parse_helpers.hpp"

namespace imp {
namespace {

using testing::errors;
using testing::program;
using testing::sexpr;

TEST(Comprehensions, ClausesInOrder) {
    EXPECT_EQ(sexpr("[i * 2 for i in xs]"), "(for (* i 2) (in i xs))");
    EXPECT_EQ(sexpr("[i for i in range(8) if i % 2 == 0]"), "(for i (in i (call range 8)) (if (== (% i 2) 0)))");
    EXPECT_EQ(sexpr("[[i, j] for i in a for j in b if i != j]"), "(for [i j] (in i a) (in j b) (if (!= i j)))");
    // An item that is a vector, and a conditional item whose `else` stops at `for`.
    EXPECT_EQ(sexpr("[[a] for a in [[1]]]"), "(for [a] (in a [[1]]))");
    EXPECT_EQ(sexpr("[if c then 1 else 2 for c in bs]"), "(for (if c 1 2) (in c bs))");
    // A plain vector is still a vector.
    EXPECT_EQ(sexpr("[[1], 2]"), "[[1] 2]");
}

TEST(Comprehensions, ContinueOverLinesInsideTheBrackets) {
    EXPECT_EQ(program("v = [i\n  for i in xs\n  if i > 0]\n"), "(let v (for i (in i xs) (if (> i 0))))\n");
}

TEST(Comprehensions, Errors) {
    EXPECT_EQ(sexpr("[i for in xs]"), "error: `in` is a keyword, so it cannot be a name; choose another name");
    EXPECT_EQ(sexpr("[i for i xs]"), "error: expected `in` after `for i`, as in `for i in range(8)`, found name `xs`");
    EXPECT_EQ(sexpr("[i for i in]"), "error: expected an expression, found `]`");
    EXPECT_EQ(sexpr("[i for i in xs if i then 1 else 2]"),
              "error: an `if` after `for` keeps the items whose condition is true, and takes no `then`; for an item "
              "chosen by a condition, write `(if c then a else b)` before the first `for`");
    EXPECT_EQ(sexpr("[i for i in xs, 2]"), "error: expected `]` to close the `[`, found `,`");
    EXPECT_EQ(sexpr("[1, i for i in xs]"), "error: expected `]` to close the `[`, found `for`");
    EXPECT_EQ(errors("v = [i for i in xs\nw = 1\n"),
              (std::vector<std::string>{"1:19: expected `]` to close the `[`, found a line break"}));
}

TEST(Comprehensions, EachClauseIsALevelOfNesting) {
    std::string text = "[1";
    for (int i = 0; i < 1200; ++i) text += " for a in b";
    EXPECT_EQ(sexpr(text + "]"), "error: expression is nested too deeply (more than 1000 levels)");
}

TEST(Let, BindingsThenBody) {
    EXPECT_EQ(sexpr("let a = 1 in a + 1"), "(let-in ((a 1)) (+ a 1))");
    EXPECT_EQ(sexpr("let a = 1, b = a * 2, in [a, b]"), "(let-in ((a 1) (b (* a 2))) [a b])");
    // The body extends as far as possible.
    EXPECT_EQ(sexpr("let a = 1 in a | b & c"), "(let-in ((a 1)) (| a (& b c)))");
    EXPECT_EQ(sexpr("2 * let a = 1 in a + 1"), "(* 2 (let-in ((a 1)) (+ a 1)))");
    EXPECT_EQ(sexpr("f(let a = 1 in a, 2)"), "(call f (let-in ((a 1)) a) 2)");
}

TEST(Let, SpreadsOverLines) {
    EXPECT_EQ(program("fn f(n) =\n  let r = n * 2,\n      s = r + 1\n  in s\nf(1)\n"),
              "(fn f (n) (let-in ((r (* n 2)) (s (+ r 1))) s))\n(call f 1)\n");
}

TEST(Let, Errors) {
    EXPECT_EQ(sexpr("let a = 1, a = 2 in a"), "error: `a` is bound twice in this `let`");
    EXPECT_EQ(sexpr("let a = 1 a"), "error: expected `in` and the body of `let`, or `,` and another binding, found "
                                    "name `a`");
    EXPECT_EQ(sexpr("let a: 1 in a"), "error: `let` bindings take `=`, not `:`: write `a = 1`");
    EXPECT_EQ(sexpr("let in a"), "error: `in` is a keyword, so it cannot be a name; choose another name");
    EXPECT_EQ(sexpr("let 1 = 2 in a"),
              "error: expected a name to bind after `let`, as in `let r = 2 in sphere(r)`, found a number");
    EXPECT_EQ(errors("v = let a = 1 in\n"), (std::vector<std::string>{"1:15: expected an expression after `in`"}));
}

TEST(Keywords, CannotBeBoundAsNames) {
    EXPECT_EQ(errors("in = 3\n"),
              (std::vector<std::string>{"1:1: `in` is a keyword, so it cannot be a name; choose another name"}));
    EXPECT_EQ(errors("fn for(a) = a\n"),
              (std::vector<std::string>{"1:4: `for` is a keyword, so it cannot be a name; choose another name"}));
    EXPECT_EQ(errors("fn f(let) = 1\n"),
              (std::vector<std::string>{"1:6: `let` is a keyword, so it cannot be a name; choose another name"}));
}

TEST(Concatenation, IsAnAdditiveOperator) {
    EXPECT_EQ(sexpr("a ++ b ++ c"), "(++ (++ a b) c)");
    EXPECT_EQ(sexpr("a ++ b * 2"), "(++ a (* b 2))");
    EXPECT_EQ(sexpr("a + b ++ c"), "(++ (+ a b) c)");
    EXPECT_EQ(errors("v = a ++\n"), (std::vector<std::string>{"1:7: expected an expression after `++`"}));
}

TEST(Conditionals, ThenAndElseMayStartLines) {
    EXPECT_EQ(program("size = if t > 5 then\n    \"big\"\n  else\n    \"small\"\n"),
              "(let size (if (> t 5) \"big\" \"small\"))\n");
    EXPECT_EQ(program("s = if c\n  then 1\n  else 2\n"), "(let s (if c 1 2))\n");
}

}  // namespace
}  // namespace imp
