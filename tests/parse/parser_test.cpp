#include <gtest/gtest.h>

#include "parse_helpers.hpp"

namespace imp {
namespace {

using testing::errors;
using testing::program;
using testing::sexpr;

TEST(Parser, Literals) {
    EXPECT_EQ(sexpr("1.5"), "1.5");
    EXPECT_EQ(sexpr(".5"), "0.5");
    EXPECT_EQ(sexpr("\"a\\nb\""), "\"a\\nb\"");
    EXPECT_EQ(sexpr("true"), "true");
    EXPECT_EQ(sexpr("[1, [2, 3], []]"), "[1 [2 3] []]");
    EXPECT_EQ(sexpr("[1, 2,]"), "[1 2]");
}

TEST(Parser, QuadricLiteralForms) {
    EXPECT_EQ(sexpr("quadric[1, 0, 0, 0, 1, 0, 0, 1, 0, -1]"), "(quadric 1 0 0 0 1 0 0 1 0 (- 1))");
    EXPECT_EQ(sexpr("quadric[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,-1]]"),
              "(quadric [1 0 0 0] [0 1 0 0] [0 0 1 0] [0 0 0 (- 1)])");
    // Called like a function, quadric is an ordinary name.
    EXPECT_EQ(sexpr("quadric(m)"), "(call quadric m)");
}

TEST(Parser, CallsWithNamedArguments) {
    EXPECT_EQ(sexpr("f(a, b, k: 2)"), "(call f a b k: 2)");
    EXPECT_EQ(sexpr("f()"), "(call f)");
    EXPECT_EQ(sexpr("f(k: 1, j: 2,)"), "(call f k: 1 j: 2)");
    EXPECT_EQ(sexpr("f(k: 1, 2)"), "error: positional arguments must come before named arguments");
    EXPECT_EQ(sexpr("f(k: 1, k: 2)"), "error: argument `k` is given twice");
}

TEST(Parser, MethodSugarPutsTheReceiverFirst) {
    EXPECT_EQ(sexpr("a.f(b, k: 1)"), "(method f a b k: 1)");
    EXPECT_EQ(sexpr("a.f"), "error: expected `(` after `.f`: `a.f(b)` calls f(a, b), found end of file");
}

TEST(Parser, Statements) {
    EXPECT_EQ(program("a = 1\nfn f(x, y = 2) = x + y\nimport \"b.imp\"\nf(a)\n"),
              "(let a 1)\n(fn f (x (y 2)) (+ x y))\n(import \"b.imp\")\n(call f a)\n");
}

TEST(Parser, ParametersTakeOptionsAndTheirLinesComment) {
    EXPECT_EQ(program("param r = 2, min: 0.5, max: 10   # the  radius \nparam s = \"a\", choices: [\"a\", \"b\"]\n"),
              "(param r 2 (min 0.5) (max 10) \"the  radius\")\n(param s \"a\" (choices [\"a\" \"b\"]))\n");
    // `param` is a name unless a name follows it at the start of a statement.
    EXPECT_EQ(program("param = 1\nparam + 1\n"), "(let param 1)\n(+ param 1)\n");
    // A line starting with `param NAME` begins a statement even after an unclosed `(`.
    EXPECT_EQ(errors("a = (1 +\nparam b = 2\n").size(), 1u);
    EXPECT_EQ(errors("param r = 1, min: 0, min: 1\n").front(),
              "1:22: option `min` is given twice");
}

TEST(Parser, SemicolonsAndBlankLinesSeparate) {
    EXPECT_EQ(program("a = 1; b = 2\n\n\n; c\n"), "(let a 1)\n(let b 2)\nc\n");
}

TEST(Parser, StatementsContinueInsideBracketsAndAfterOperators) {
    EXPECT_EQ(program("a = f(1,\n  2)\nb = 1 +\n  2\nc = if x then\n 1 else\n 2\n"),
              "(let a (call f 1 2))\n(let b (+ 1 2))\n(let c (if x 1 2))\n");
}

TEST(Parser, EmptyProgram) {
    EXPECT_EQ(program(""), "");
    EXPECT_EQ(program("# only a comment\n\n"), "");
}

TEST(Parser, FunctionParameterRules) {
    EXPECT_EQ(errors("fn f(a, a) = 1"), (std::vector<std::string>{"1:9: parameter `a` is declared twice"}));
    EXPECT_EQ(errors("fn f(a = 1, b) = 1"),
              (std::vector<std::string>{"1:13: parameter `b` needs a default value, because an earlier "
                                        "parameter has one"}));
}

TEST(Parser, RecoversAndReportsEveryError) {
    auto e = errors("a = (1 +\nb = 2\nc = 3 3\nd = )\nfn = 1\nok = 1\n");
    ASSERT_EQ(e.size(), 4u);
    EXPECT_EQ(e[0], "1:8: expected an expression after `+`");
    EXPECT_EQ(e[1], "3:7: expected a line break or `;` after the statement, found a number");
    EXPECT_EQ(e[2], "4:5: expected an expression, found `)`");
    EXPECT_EQ(e[3], "5:4: expected a function name after `fn`, found `=`");
}

TEST(Parser, MissingOperandAtLineEndPointsAtTheOperator) {
    EXPECT_EQ(errors("x = 1 +"), (std::vector<std::string>{"1:7: expected an expression after `+`"}));
    EXPECT_EQ(errors("x = 1 *\ny = 2\n"), (std::vector<std::string>{"1:7: expected an expression after `*`"}));
    EXPECT_EQ(errors("a = 1 |; b = 2"), (std::vector<std::string>{"1:7: expected an expression after `|`"}));
    EXPECT_EQ(errors("a = -"), (std::vector<std::string>{"1:5: expected an expression after `-`"}));
    EXPECT_EQ(errors("a ="), (std::vector<std::string>{"1:3: expected an expression after `=`"}));
    EXPECT_EQ(errors("a = if true then"), (std::vector<std::string>{"1:13: expected an expression after `then`"}));
    // Elsewhere the error stays at what was found instead.
    EXPECT_EQ(errors("a = 1 + )"), (std::vector<std::string>{"1:9: expected an expression, found `)`"}));
    EXPECT_EQ(errors("a = [1,\nfn f() = 1"),
              (std::vector<std::string>{"1:8: expected an expression, found a line break"}));
    SourceFile file("t.imp", "x = 1 +");
    EXPECT_TRUE(parse_program(file, 0).incomplete);
}

TEST(Parser, NamedArgumentsAndDefaultsSuggestTheirSeparator) {
    EXPECT_EQ(errors("s = sphere(r=1)"),
              (std::vector<std::string>{"1:13: named arguments take `:`, not `=`: write `r: 1`"}));
    EXPECT_EQ(errors("s = f(1, k = [1, 2] * 3)"),
              (std::vector<std::string>{"1:12: named arguments take `:`, not `=`: write `k: [1, 2] * 3`"}));
    EXPECT_EQ(errors("s = f(k = )"),
              (std::vector<std::string>{"1:9: named arguments take `:`, not `=`: write `k: ...`"}));
    EXPECT_EQ(errors("fn f(a, b: 2) = a"),
              (std::vector<std::string>{"1:10: parameter defaults take `=`, not `:`: write `b = 2`"}));
    // `==` is a comparison, an argument like any other.
    EXPECT_EQ(sexpr("f(a == 1)"), "(call f (== a 1))");
}

TEST(Parser, UnclosedBracketNotesWhereItOpened) {
    SourceFile file("t.imp", "a = f(1, 2\nb = 3\n");
    ParseResult r = parse_program(file, 0);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].message, "expected `)` to close the `(`, found a line break");
    ASSERT_EQ(r.errors[0].notes.size(), 1u);
    EXPECT_EQ(r.errors[0].notes[0].message, "opened here");
    EXPECT_EQ(r.errors[0].notes[0].span.begin, 5u);
    // The statement after the mistake still parses.
    ASSERT_EQ(r.program->statements.size(), 1u);
}

TEST(Parser, ScannerErrorsAreReported) {
    auto e = errors("a = 1 @ 2\nb = \"x\\q\"\n");
    ASSERT_EQ(e.size(), 2u);
    EXPECT_EQ(e[0], "1:7: unexpected character `@`");
    EXPECT_EQ(e[1], "2:7: unknown escape `\\q` in string; the escapes are \\\", \\\\ and \\n");
}

TEST(Parser, StopsAfterTwentyErrors) {
    std::string text;
    for (int i = 0; i < 30; ++i) text += "a = )\n";
    SourceFile file("t.imp", text);
    ParseResult r = parse_program(file, 0);
    EXPECT_EQ(r.errors.size(), kMaxSyntaxErrors);
    ASSERT_FALSE(r.errors.back().notes.empty());
    EXPECT_EQ(r.errors.back().notes.back().message, "stopped after 20 errors");
}

TEST(Parser, IncompleteInputIsFlagged) {
    for (const char* text : {"a = (1 +", "f(1, 2", "fn f(a) =", "if c then 1"}) {
        SourceFile file("t.imp", text);
        EXPECT_TRUE(parse_program(file, 0).incomplete) << text;
    }
    SourceFile file("t.imp", "a = )");
    EXPECT_FALSE(parse_program(file, 0).incomplete);
}

TEST(Parser, DeepNestingIsAnErrorNotACrash) {
    std::string deep(200000, '(');
    SourceFile file("t.imp", deep + "1" + std::string(200000, ')'));
    ParseResult r = parse_program(file, 0);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].message, "expression is nested too deeply (more than 1000 levels)");
    EXPECT_EQ(r.errors[0].span.begin, 1000u);
}

TEST(Parser, LongOperatorChainsAreBoundedToo) {
    std::string chain = "1";
    for (int i = 0; i < 5000; ++i) chain += " + 1";
    SourceFile file("t.imp", chain);
    ParseResult r = parse_program(file, 0);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].message, "expression is nested too deeply (more than 1000 levels)");
    // Deep but legal nesting parses.
    std::string ok = std::string(500, '-') + "1";
    EXPECT_EQ(sexpr(ok).substr(0, 6), "(- (- ");
}

TEST(Parser, SpansCoverTheWholeConstruct) {
    SourceFile file("t.imp", "x = foo(1, 2) + 3");
    ParseResult r = parse_program(file, 0);
    ASSERT_TRUE(r.ok());
    const auto& let = std::get<LetStmt>(r.program->statements[0].node);
    EXPECT_EQ(let.value->span.begin, 4u);
    EXPECT_EQ(let.value->span.end, 17u);
    const auto& plus = std::get<BinaryExpr>(let.value->node);
    EXPECT_EQ(plus.op_span.begin, 14u);
    EXPECT_EQ(plus.left->span.end, 13u);
}

}  // namespace
}  // namespace imp
