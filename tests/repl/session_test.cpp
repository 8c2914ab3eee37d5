// Piped sessions: what an input prints, and that failures leave the session as it was.

#include <gtest/gtest.h>

#include "repl_session.hpp"

namespace imp {
namespace {

using test::run_session;

TEST(ReplSession, ExpressionPrintsItsValue) {
    auto t = run_session("1 + 2\n[1, 2 * 3]\n\"text\"\n");
    EXPECT_EQ(t.out, "3\n[1, 6]\ntext\n");
    EXPECT_EQ(t.err, "");
    EXPECT_EQ(t.status, 0);
}

TEST(ReplSession, BindingPrintsNothingAndIsKept) {
    auto t = run_session("a = 2\nfn twice(v) = 2 * v\ntwice(a) + 1\n");
    EXPECT_EQ(t.out, "5\n");
    EXPECT_EQ(t.err, "");
}

TEST(ReplSession, HidingABuiltinWarnsAndTheBindingIsKept) {
    auto t = run_session("x = 3\nx\n");
    EXPECT_EQ(t.out, "3\n");
    EXPECT_EQ(t.err,
              "<repl>:1:1: warning: `x` hides the coordinate field `x`: from here on `x` means this binding, "
              "not the x coordinate; choose another name to keep the coordinate\n"
              " 1 | x = 3\n"
              "   | ^\n");
    EXPECT_EQ(t.status, 0);
}

TEST(ReplSession, NilIsNotEchoed) {
    auto t = run_session("print(4, 5)\n");
    EXPECT_EQ(t.out, "4 5\n");
}

TEST(ReplSession, ErrorShowsCaretAndSessionGoesOn) {
    auto t = run_session("a = 2\nb = a + nope\na * 10\n");
    EXPECT_EQ(t.out, "20\n");
    EXPECT_NE(t.err.find("<repl>:1:9: error: unknown name `nope`"), std::string::npos) << t.err;
    EXPECT_NE(t.err.find("   |         ^~~~"), std::string::npos) << t.err;
    // Piped, a session in which an input failed ends with status 1.
    EXPECT_EQ(t.status, 1);
}

TEST(ReplSession, FailedInputLeavesNoBindings) {
    // Both statements are undone: `c` was bound before `d` failed.
    auto t = run_session("c = 1; d = nope\nc\nc = 3\nc\n");
    EXPECT_EQ(t.out, "3\n");
    EXPECT_NE(t.err.find("unknown name `c`"), std::string::npos) << t.err;
}

TEST(ReplSession, OpenBracketContinuesOnNextLine) {
    auto t = run_session("[1,\n2]\nv = [3,\n  4,\n  5]\nv\n");
    EXPECT_EQ(t.out, "[1, 2]\n[3, 4, 5]\n");
    EXPECT_EQ(t.err, "");
}

TEST(ReplSession, TrailingOperatorContinues) {
    auto t = run_session("1 +\n2\n");
    EXPECT_EQ(t.out, "3\n");
}

TEST(ReplSession, InputLeftOpenAtEndIsReported) {
    auto t = run_session("[1,\n");
    EXPECT_EQ(t.out, "");
    EXPECT_NE(t.err.find("error: expected an expression, found end of file"), std::string::npos) << t.err;
    EXPECT_EQ(t.status, 1);
}

TEST(ReplSession, QuitStopsReading) {
    auto t = run_session("1\n:quit\n2\n");
    EXPECT_EQ(t.out, "1\n");
    EXPECT_EQ(t.status, 0);
}

TEST(ReplSession, ShortCommandPrefixes) {
    auto t = run_session("7\n:q\n8\n");
    EXPECT_EQ(t.out, "7\n");
}

TEST(ReplSession, UnknownCommandSuggestsNearest) {
    auto t = run_session(":lsit\n:l\n1\n");
    EXPECT_EQ(t.out, "1\n");
    EXPECT_NE(t.err.find("error: unknown command `:lsit`; did you mean `:list`?"), std::string::npos) << t.err;
    EXPECT_NE(t.err.find("error: `:l` could be :load or :list"), std::string::npos) << t.err;
}

TEST(ReplSession, CommandWithoutArgumentsRefusesThem) {
    auto t = run_session(":list everything\n");
    EXPECT_EQ(t.err, "error: `:list` takes no arguments\n");
}

TEST(ReplSession, BlankAndCommentLinesPrintNothing) {
    auto t = run_session("\n   \n# a comment\n2\n");
    EXPECT_EQ(t.out, "2\n");
    EXPECT_EQ(t.err, "");
}

TEST(ReplSession, WindowsLineEndings) {
    auto t = run_session("1 + 1\r\n[2,\r\n3]\r\n");
    EXPECT_EQ(t.out, "2\n[2, 3]\n");
}

TEST(ReplSession, HandleRunsOneInput) {
    std::ostringstream out, err;
    ReplOptions options;
    options.out = &out;
    options.err = &err;
    Repl repl(options);
    EXPECT_TRUE(repl.handle("k = 4"));
    EXPECT_TRUE(repl.handle("k * k"));
    EXPECT_FALSE(repl.handle(":quit"));
    EXPECT_EQ(out.str(), "16\n");
}

}  // namespace
}  // namespace imp
