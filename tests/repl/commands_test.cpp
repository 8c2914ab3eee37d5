// The commands: :list, :ast, :help, :at and :mesh as a piped session sees them.

#include <sstream>

#include <gtest/gtest.h>

#include "repl/commands.hpp"
#include "repl_session.hpp"

namespace imp {
namespace {

using test::run_session;

TEST(CommandTable, FindsNamesAndUniquePrefixes) {
    EXPECT_EQ(find_command("quit").command->id, CommandId::Quit);
    EXPECT_EQ(find_command("q").command->id, CommandId::Quit);
    EXPECT_EQ(find_command("re").command->id, CommandId::Reload);
    EXPECT_EQ(find_command("a").command, nullptr);   // :ast and :at
    EXPECT_EQ(find_command("a").ambiguous.size(), 2u);
    EXPECT_EQ(find_command("at").command->id, CommandId::At);   // exact beats prefix
    EXPECT_EQ(find_command("zz").command, nullptr);
    EXPECT_TRUE(find_command("zz").ambiguous.empty());
    EXPECT_EQ(command_usage(*find_command("at").command), ":at SHAPE x y z");
}

TEST(CommandTable, EveryCommandHasHelp) {
    for (const Command& c : commands()) {
        EXPECT_FALSE(c.name.empty());
        EXPECT_FALSE(c.summary.empty()) << c.name;
    }
}

TEST(ListCommand, BindingsWithTypes) {
    auto t = run_session("r = 2\nv = [1, 2]\nfn f(a, b = 1) = a + b\nfield = x * x\n:list\n");
    EXPECT_EQ(t.out,
              "  r      number    2\n"
              "  v      vector    [1, 2]\n"
              "  f      function  fn f(a, b = ...)\n"
              "  field  field     <field, 2 nodes>\n");
}

TEST(ListCommand, ProfilesShowTheirSummary) {
    EXPECT_EQ(run_session("c = circle(1)\n:list\n").out,
              "  c  profile  circle profile, 8 nodes, bounds [[-1, -1], [1, 1]]\n");
}

TEST(ListCommand, EmptySession) {
    EXPECT_EQ(run_session(":list\n").out, "no bindings yet\n");
}

TEST(AstCommand, PrintsTree) {
    auto t = run_session(":ast 1 + 2 * 3\n:ast a = -x\n");
    EXPECT_EQ(t.out, "(+ 1 (* 2 3))\n(let a (- x))\n");
}

TEST(AstCommand, SyntaxErrorIsShown) {
    auto t = run_session(":ast 1 +* 2\n:ast\n");
    EXPECT_EQ(t.out, "");
    EXPECT_NE(t.err.find("error: expected an expression"), std::string::npos) << t.err;
    EXPECT_NE(t.err.find("error: `:ast` needs an expression or statement: :ast EXPR"), std::string::npos);
}

TEST(HelpCommand, OverviewListsCommandsAndBuiltins) {
    auto t = run_session(":help\n");
    EXPECT_NE(t.out.find(":at SHAPE x y z"), std::string::npos);
    EXPECT_NE(t.out.find(":mesh SHAPE [OUT] [options]"), std::string::npos);
    EXPECT_NE(t.out.find("clamp(v, lo, hi)"), std::string::npos);
    EXPECT_NE(t.out.find("\nmath:\n"), std::string::npos);
}

TEST(HelpCommand, LongDescriptionsWrapInsteadOfBeingCut) {
    auto t = run_session(":help\n:help plane\n");
    // plane's doc reads "normal . p <= offset": a cut at the first ". " ended it there.
    std::size_t count = 0, at = 0;
    while ((at = t.out.find("or use bounded().", at)) != std::string::npos) ++count, ++at;
    EXPECT_EQ(count, 2u) << t.out;
    std::istringstream lines(t.out);
    for (std::string line; std::getline(lines, line);) {
        const bool one_word = line.find(' ', line.find_first_not_of(' ')) == std::string::npos;
        EXPECT_TRUE(line.size() <= 80 || one_word) << line;
    }
}

TEST(HelpCommand, OneBuiltin) {
    auto t = run_session(":help clamp\n");
    EXPECT_EQ(t.out.rfind("clamp(v, lo, hi)   [math]\n", 0), 0u) << t.out;
    EXPECT_NE(t.out.find("  example: "), std::string::npos) << t.out;
}

TEST(HelpCommand, OneCommandWithOrWithoutColon) {
    auto with = run_session(":help :at\n");
    auto without = run_session(":help at\n");
    EXPECT_EQ(with.out.rfind(":at SHAPE x y z\n", 0), 0u) << with.out;
    EXPECT_EQ(with.out, without.out);
}

TEST(HelpCommand, Category) {
    auto t = run_session(":help output\n");
    EXPECT_EQ(t.out.rfind("output:\n", 0), 0u) << t.out;
    EXPECT_NE(t.out.find("print(values...)"), std::string::npos);
}

TEST(HelpCommand, BoundName) {
    auto t = run_session("r = 3\n:help r\n");
    EXPECT_EQ(t.out, "r: a number bound in this session: 3\n");
}

TEST(HelpCommand, UnknownTopicSuggestsNearest) {
    auto t = run_session(":help clmap\n");
    EXPECT_EQ(t.out, "");
    EXPECT_EQ(t.err, "error: no help for `clmap`; did you mean `clamp`? (:help lists every topic)\n");
}

TEST(AtCommand, TableForAFieldSphere) {
    auto t = run_session("f = x*x + y*y + z*z - 4\n:at f 2 0 0\n");
    EXPECT_EQ(t.out,
              "f at [2, 0, 0]\n"
              "  value                  0\n"
              "  gradient               [4, 0, 0]\n"
              "  normal                 [1, 0, 0]\n"
              "  mean curvature H       0.5\n"
              "  Gaussian curvature K   0.25\n"
              "  principal k1, k2       0.5, 0.5\n");
    EXPECT_EQ(t.err, "");
}

TEST(AtCommand, ExpressionAndVectorPoint) {
    auto t = run_session(":at x*x + y*y - 9 [0, 3, 0]\n");
    EXPECT_EQ(t.err, "");
    EXPECT_NE(t.out.find("x*x + y*y - 9 at [0, 3, 0]\n"), std::string::npos) << t.out;
    // A cylinder of radius 3: H = 1/(2r), K = 0.
    EXPECT_NE(t.out.find("  mean curvature H       0.16666666666666666\n"), std::string::npos) << t.out;
    EXPECT_NE(t.out.find("  Gaussian curvature K   0\n"), std::string::npos) << t.out;
}

TEST(AtCommand, CoordinatesMayBeExpressions) {
    auto t = run_session("r = 2\n:at x r/2 0 -1\n");
    EXPECT_NE(t.out.find("x at [1, 0, -1]\n  value                  1\n"), std::string::npos) << t.out;
}

TEST(AtCommand, VanishingGradientSaysSo) {
    auto t = run_session(":at x*x + y*y - z*z 0 0 0\n");
    EXPECT_NE(t.out.find("  normal                 undefined (gradient vanishes)\n"), std::string::npos) << t.out;
    EXPECT_NE(t.out.find("  Gaussian curvature K   undefined (gradient vanishes)\n"), std::string::npos);
    EXPECT_EQ(t.out.find("nan"), std::string::npos);
}

TEST(AtCommand, WrongArguments) {
    auto t = run_session(":at 3 1 0 0\n:at x 1 0\n:at x 1 0 true\n:at nope 1 0 0\n");
    EXPECT_EQ(t.out, "");
    EXPECT_NE(t.err.find("error: `:at` needs a shape or a field; `3` is a number"), std::string::npos) << t.err;
    EXPECT_NE(t.err.find("error: `:at` needs a shape and a point"), std::string::npos) << t.err;
    EXPECT_NE(t.err.find("error: the point's z must be a number; `true` is a bool"), std::string::npos) << t.err;
    EXPECT_NE(t.err.find("<at>:1:1: error: unknown name `nope`"), std::string::npos) << t.err;
}

TEST(MeshCommand, PassesShapeAndOptionsThrough) {
    std::vector<std::string> seen;
    std::size_t nodes = 0;
    auto mesh = [&](const Shape& s, const std::vector<std::string>& args, std::ostream& out, std::ostream&) {
        seen = args;
        nodes = s.graph->count_reachable(s.node);
        out << "meshed\n";
        return 0;
    };
    auto t = run_session("f = x*x + y*y + z*z - 1\n:mesh f out.glb --resolution 8 --bounds \"-1,-1,-1,1,1,1\"\n", mesh);
    EXPECT_EQ(t.out, "meshed\n");
    EXPECT_EQ(seen, (std::vector<std::string>{"out.glb", "--resolution", "8", "--bounds", "-1,-1,-1,1,1,1"}));
    EXPECT_EQ(nodes, 10u);
}

TEST(MeshCommand, NeedsAShape) {
    int calls = 0;
    auto mesh = [&](const Shape&, const std::vector<std::string>&, std::ostream&, std::ostream&) { return ++calls; };
    auto t = run_session(":mesh\n:mesh 3 out.glb\n", mesh);
    EXPECT_EQ(calls, 0);
    EXPECT_NE(t.err.find("error: `:mesh` needs a shape, and may take a file to write: :mesh SHAPE [OUT] [options]"),
              std::string::npos) << t.err;
    EXPECT_NE(t.err.find("error: `:mesh` needs a shape or a field; `3` is a number"), std::string::npos) << t.err;
}

TEST(MeshCommand, TakesAnyExpressionAndAnOptionalFile) {
    std::vector<std::vector<std::string>> seen;
    auto mesh = [&](const Shape&, const std::vector<std::string>& args, std::ostream&, std::ostream&) {
        seen.push_back(args);
        return 0;
    };
    auto t = run_session(
        "ball = sphere(1)\n"
        ":mesh gyroid(0.3, 0.05) & sphere(2) g.glb --resolution 24\n"
        ":mesh ball --resolution 8\n"
        ":mesh ball - sphere(0.5).move(1, 0, 0) \"cut ball.stl\"\n"
        ":mesh ball -o out.ply\n",
        mesh);
    EXPECT_EQ(t.err, "");
    ASSERT_EQ(seen.size(), 4u);
    EXPECT_EQ(seen[0], (std::vector<std::string>{"g.glb", "--resolution", "24"}));
    EXPECT_EQ(seen[1], (std::vector<std::string>{"ball.glb", "--resolution", "8"}));
    EXPECT_EQ(seen[2], (std::vector<std::string>{"cut ball.stl"}));
    EXPECT_EQ(seen[3], (std::vector<std::string>{"-o", "out.ply"}));
}

}  // namespace
}  // namespace imp
