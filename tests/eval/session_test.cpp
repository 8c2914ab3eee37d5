#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "eval/session.hpp"

namespace imp {
namespace {

class SessionTest : public ::testing::Test {
protected:
    std::ostringstream out_;
    Interpreter in_{{&out_}};
    Session session_{in_};
};

TEST_F(SessionTest, StatementsAccumulate) {
    EXPECT_TRUE(session_.submit("a = 2").ok());
    EXPECT_TRUE(session_.submit("fn f(v) = v * a").ok());
    Session::Outcome o = session_.submit("f(21)");
    ASSERT_TRUE(o.ok());
    EXPECT_EQ(o.value->as_number(), 42.0);
    ASSERT_NE(in_.lookup(session_.module(), "a"), nullptr);
}

TEST_F(SessionTest, HidingABuiltinWarnsOnceAndBindingItAgainDoesNot) {
    Session::Outcome first = session_.submit("x = 3");
    ASSERT_TRUE(first.ok());
    ASSERT_EQ(first.warnings.size(), 1u);
    EXPECT_NE(first.warnings[0].message.find("`x` hides the coordinate field `x`"), std::string::npos);
    Session::Outcome again = session_.submit("x = 4");
    ASSERT_TRUE(again.ok());
    EXPECT_TRUE(again.warnings.empty());
}

TEST_F(SessionTest, AFailedInputLeavesTheStateUnchanged) {
    ASSERT_TRUE(session_.submit("a = 1").ok());
    Session::Outcome bad = session_.submit("b = 2; c = nope; d = 4");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.errors[0].message, "unknown name `nope`");
    EXPECT_EQ(in_.lookup(session_.module(), "b"), nullptr);
    EXPECT_EQ(in_.lookup(session_.module(), "c"), nullptr);
    EXPECT_EQ(in_.binding_names(session_.module()), std::vector<std::string>{"a"});
    // b can now be bound: the failed input left nothing behind.
    EXPECT_TRUE(session_.submit("b = 5").ok());
    // A failed rebinding leaves the old value in place.
    EXPECT_FALSE(session_.submit("a = 3; oops").ok());
    EXPECT_EQ(in_.lookup(session_.module(), "a")->as_number(), 1.0);
}

TEST_F(SessionTest, ImportingAFileBindsWhatItDefinesOrNothing) {
    const auto folder = std::filesystem::temp_directory_path() / ("imp-session-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    std::ofstream(folder / "good.imp") << "r = 2\nfn twice(v) = 2 * v\n";
    std::ofstream(folder / "a \"quoted\" name.imp") << "q = 1\n";
    std::ofstream(folder / "bad.imp") << "s = 1\nt = nope\n";
    Session::Outcome good = session_.import_file((folder / "good.imp").string());
    ASSERT_TRUE(good.ok());
    EXPECT_EQ(session_.submit("twice(r)").value->as_number(), 4.0);
    // Any file name, quotes included: the path is not spliced into source text.
    EXPECT_TRUE(session_.import_file((folder / "a \"quoted\" name.imp").string()).ok());
    EXPECT_NE(in_.lookup(session_.module(), "q"), nullptr);
    Session::Outcome bad = session_.import_file((folder / "bad.imp").string());
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.errors[0].message, "unknown name `nope`");
    EXPECT_EQ(in_.lookup(session_.module(), "s"), nullptr);
    EXPECT_EQ(in_.binding_names(session_.module()), (std::vector<std::string>{"r", "twice", "q"}));
    Session::Outcome missing = session_.import_file((folder / "missing.imp").string());
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.errors[0].message.find("cannot import"), 0u) << missing.errors[0].message;
    std::filesystem::remove_all(folder);
}

// Trying a variation is what a session is for: a name bound again replaces its
// value, for later inputs and for functions that use it, and lists once.
TEST_F(SessionTest, ANameCanBeBoundAgain) {
    ASSERT_TRUE(session_.submit("r = 1").ok());
    ASSERT_TRUE(session_.submit("fn area() = pi * r * r").ok());
    ASSERT_TRUE(session_.submit("r = 2").ok());
    EXPECT_EQ(in_.lookup(session_.module(), "r")->as_number(), 2.0);
    Session::Outcome o = session_.submit("area()");
    ASSERT_TRUE(o.ok());
    EXPECT_DOUBLE_EQ(o.value->as_number(), 4.0 * 3.141592653589793);
    EXPECT_EQ(in_.binding_names(session_.module()), (std::vector<std::string>{"area", "r"}));
    ASSERT_TRUE(session_.submit("fn area() = 0").ok());
    EXPECT_EQ(session_.submit("area()").value->as_number(), 0.0);
}

// With many bindings the scope keeps an index; undoing a rebinding must bring the
// older binding back into it.
TEST_F(SessionTest, UndoingARebindingInALargeScopeRestoresTheOlderValue) {
    for (int i = 0; i < 20; ++i) ASSERT_TRUE(session_.submit("v" + std::to_string(i) + " = " + std::to_string(i)).ok());
    EXPECT_FALSE(session_.submit("v3 = 300; v4 = 400; nope").ok());
    EXPECT_EQ(in_.lookup(session_.module(), "v3")->as_number(), 3.0);
    EXPECT_EQ(in_.lookup(session_.module(), "v4")->as_number(), 4.0);
    ASSERT_TRUE(session_.submit("v3 = 30").ok());
    EXPECT_EQ(in_.lookup(session_.module(), "v3")->as_number(), 30.0);
    EXPECT_EQ(in_.binding_names(session_.module()).size(), 20u);
}

TEST_F(SessionTest, IncompleteInputAsksForMore) {
    Session::Outcome o = session_.submit("a = (1 +");
    EXPECT_TRUE(o.incomplete);
    EXPECT_TRUE(o.errors.empty());
    EXPECT_EQ(in_.lookup(session_.module(), "a"), nullptr);
    Session::Outcome done = session_.submit("a = (1 +\n 2)");
    EXPECT_TRUE(done.ok());
    EXPECT_EQ(in_.lookup(session_.module(), "a")->as_number(), 3.0);
}

TEST_F(SessionTest, SyntaxErrorsRenderAgainstTheInput) {
    Session::Outcome o = session_.submit("a = )");
    ASSERT_FALSE(o.ok());
    std::ostringstream err;
    in_.render(err, o.errors);
    EXPECT_EQ(err.str(), "<repl>:1:5: error: expected an expression, found `)`\n 1 | a = )\n   |     ^\n");
}

TEST_F(SessionTest, AstPrintsWithoutRunning) {
    std::vector<Diagnostic> errors;
    EXPECT_EQ(session_.ast("a | b & c - d\nprint(1)", errors), "(| a (& b (- c d)))\n(call print 1)\n");
    EXPECT_TRUE(errors.empty());
    EXPECT_EQ(out_.str(), "");
    EXPECT_EQ(session_.ast("(", errors), "");
    EXPECT_EQ(errors.size(), 1u);
}

TEST_F(SessionTest, PrintOutputGoesToTheInterpretersStream) {
    session_.submit("print(\"hi\", 1 + 1)");
    EXPECT_EQ(out_.str(), "hi 2\n");
}

}  // namespace
}  // namespace imp

namespace imp {
namespace {

namespace fs = std::filesystem;

// Imports in a session: a failed one is undone completely, so that fixing the file
// and importing it again works, and later unknown names are still reported.
class SessionImportTest : public SessionTest {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("imp-session-test-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    void write(const std::string& text) { std::ofstream(dir_ / "part.imp") << text; }
    std::string import_line() const { return "import \"" + (dir_ / "part.imp").string() + "\""; }

    fs::path dir_;
};

TEST_F(SessionImportTest, AFixedFileCanBeImportedAgain) {
    write("k = nope\n");
    Session::Outcome bad = session_.submit(import_line());
    ASSERT_EQ(bad.errors.size(), 1u);
    EXPECT_EQ(bad.errors[0].message, "unknown name `nope`");
    // Unknown names in the session are reported again after the undo.
    Session::Outcome unknown = session_.submit("k + 1");
    ASSERT_EQ(unknown.errors.size(), 1u);
    EXPECT_EQ(unknown.errors[0].message, "unknown name `k`");
    write("k = 41\n");
    Session::Outcome fixed = session_.submit(import_line());
    ASSERT_TRUE(fixed.ok()) << fixed.errors[0].message;
    EXPECT_EQ(session_.submit("k + 1").value->as_number(), 42.0);
}

}  // namespace
}  // namespace imp
