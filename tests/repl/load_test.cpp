// :load and :reload, and `imp repl FILE`'s first load.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "repl_session.hpp"

namespace imp {
namespace {

namespace fs = std::filesystem;

class LoadTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("imp-repl-load-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "lib");
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string write(const std::string& name, const std::string& text) {
        fs::path p = dir_ / name;
        std::ofstream(p) << text;
        return p.string();
    }

    fs::path dir_;
};

TEST_F(LoadTest, BindingsJoinTheSession) {
    std::string path = write("a.imp", "r = 2\nfn area(s) = s * s\n");
    auto t = test::run_session(":load " + path + "\narea(r) + 1\n");
    EXPECT_EQ(t.out, "loaded " + path + ": 2 bindings added, 2 in the session\n5\n");
    EXPECT_EQ(t.err, "");
}

TEST_F(LoadTest, ImportsAreRelativeToTheScript) {
    write("lib/unit.imp", "unit = 1\n");
    std::string path = write("main.imp", "import \"lib/unit.imp\"\ntwo = unit + 1\n");
    auto t = test::run_session(":load " + path + "\n[unit, two]\n");
    EXPECT_EQ(t.out, "loaded " + path + ": 2 bindings added, 2 in the session\n[1, 2]\n");
    EXPECT_EQ(t.err, "");
}

TEST_F(LoadTest, FailingScriptLeavesSessionAsItWas) {
    std::string path = write("bad.imp", "good = 1\nbad = nope\n");
    auto t = test::run_session("mine = 7\n:load " + path + "\ngood\nmine\n");
    EXPECT_EQ(t.out, "7\n");
    EXPECT_NE(t.err.find("bad.imp:2:7: error: unknown name `nope`"), std::string::npos) << t.err;
    EXPECT_NE(t.err.find("<repl>:1:1: error: unknown name `good`"), std::string::npos) << t.err;
}

TEST_F(LoadTest, MissingFile) {
    auto t = test::run_session(":load " + (dir_ / "none.imp").string() + "\n:load\n1\n");
    EXPECT_EQ(t.out, "1\n");
    EXPECT_NE(t.err.find("error: cannot read `"), std::string::npos) << t.err;
    EXPECT_NE(t.err.find("error: `:load` needs one file: :load FILE"), std::string::npos) << t.err;
}

TEST_F(LoadTest, ReloadReadsTheFileAgainAndKeepsTypedBindings) {
    std::string path = write("s.imp", "size = 1\n");
    std::ostringstream out, err;
    ReplOptions options;
    options.out = &out;
    options.err = &err;
    Repl repl(options);
    ASSERT_TRUE(repl.load(path));
    EXPECT_TRUE(repl.handle("double = size * 2"));
    EXPECT_TRUE(repl.handle("print(\"typed\")"));
    write("s.imp", "size = 5\n");
    EXPECT_TRUE(repl.handle(":reload"));
    EXPECT_TRUE(repl.handle("[size, double]"));
    // The typed binding was recomputed from the new size; print() did not run again.
    EXPECT_EQ(out.str(), "typed\nreloaded " + path + ": 2 bindings in the session\n[5, 10]\n");
    EXPECT_EQ(err.str(), "");
}

TEST_F(LoadTest, ReloadOfABrokenFileKeepsTheOldSession) {
    std::string path = write("s.imp", "size = 1\n");
    std::ostringstream out, err;
    ReplOptions options;
    options.out = &out;
    options.err = &err;
    Repl repl(options);
    ASSERT_TRUE(repl.load(path));
    write("s.imp", "size = (1\n");
    EXPECT_FALSE(repl.reload());
    EXPECT_TRUE(repl.handle("size"));
    EXPECT_EQ(out.str(), "1\n");
    EXPECT_NE(err.str().find("s.imp:2:1: error: expected `)`"), std::string::npos) << err.str();
    EXPECT_NE(err.str().find("failed to load; the session is unchanged"), std::string::npos) << err.str();
}

TEST_F(LoadTest, ReloadDropsInputsThatNoLongerWork) {
    std::string path = write("s.imp", "size = 1\n");
    std::ostringstream out, err;
    ReplOptions options;
    options.out = &out;
    options.err = &err;
    Repl repl(options);
    ASSERT_TRUE(repl.load(path));
    EXPECT_TRUE(repl.handle("v = [size, 0]"));
    write("s.imp", "length = 1\n");
    EXPECT_TRUE(repl.reload());
    EXPECT_TRUE(repl.handle("length"));
    EXPECT_EQ(out.str(), "1\n");
    EXPECT_NE(err.str().find("error: after the reload, this earlier input fails and was dropped: v = [size, 0]"),
              std::string::npos) << err.str();
    EXPECT_NE(err.str().find("unknown name `size`"), std::string::npos) << err.str();
}

TEST_F(LoadTest, LoadingTheSameFileAgainReloads) {
    std::string path = write("s.imp", "size = 1\n");
    std::ostringstream out, err;
    ReplOptions options;
    options.out = &out;
    options.err = &err;
    Repl repl(options);
    ASSERT_TRUE(repl.load(path));
    write("s.imp", "size = 3\n");
    ASSERT_TRUE(repl.load(path));
    EXPECT_TRUE(repl.handle("size"));
    EXPECT_EQ(out.str(), "3\n");
    EXPECT_EQ(err.str(), "");
}

TEST_F(LoadTest, FailedImportCanBeRetriedAndHidesNoErrors) {
    std::string path = write("t.imp", "t = nope\n");
    std::ostringstream out, err;
    ReplOptions options;
    options.out = &out;
    options.err = &err;
    Repl repl(options);
    EXPECT_TRUE(repl.handle("kept = 1"));
    EXPECT_TRUE(repl.handle("import \"" + path + "\""));
    EXPECT_NE(err.str().find("t.imp:1:5: error: unknown name `nope`"), std::string::npos) << err.str();
    err.str("");
    // Later mistakes are still reported.
    EXPECT_TRUE(repl.handle("zzz"));
    EXPECT_NE(err.str().find("unknown name `zzz`"), std::string::npos) << err.str();
    write("t.imp", "t = 4\n");
    EXPECT_TRUE(repl.handle("import \"" + path + "\""));
    EXPECT_TRUE(repl.handle("[t, kept]"));
    EXPECT_EQ(out.str(), "[4, 1]\n");
}

TEST_F(LoadTest, FailedLoadCanBeRetried) {
    std::string path = write("t.imp", "t = nope\n");
    auto t = test::run_session(":load " + path + "\nzzz\n");
    EXPECT_NE(t.err.find("unknown name `zzz`"), std::string::npos) << t.err;
    std::ostringstream out, err;
    ReplOptions options;
    options.out = &out;
    options.err = &err;
    Repl repl(options);
    EXPECT_FALSE(repl.load(path));
    write("t.imp", "t = 4\n");
    EXPECT_TRUE(repl.load(path));
    EXPECT_TRUE(repl.handle("t"));
    EXPECT_EQ(out.str(), "4\n");
}

TEST_F(LoadTest, ReloadWithNothingLoaded) {
    auto t = test::run_session(":reload\n");
    EXPECT_EQ(t.err, "error: nothing to reload: no script has been loaded (:load FILE)\n");
}

TEST_F(LoadTest, PathWithQuotesAndSpaces) {
    std::string path = write("my \"odd\" file.imp", "odd = 9\n");
    auto t = test::run_session(":load '" + path + "'\nodd\n");
    EXPECT_EQ(t.out, "loaded " + path + ": 1 binding added, 1 in the session\n9\n");
    EXPECT_EQ(t.err, "");
}

}  // namespace
}  // namespace imp
