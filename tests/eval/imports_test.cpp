#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "eval/interpreter.hpp"

namespace imp {
namespace {

namespace fs = std::filesystem;

// A scratch folder of script files, removed afterwards.
class ImportTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("imp-import-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_ / "lib");
    }
    void TearDown() override { fs::remove_all(dir_); }

    void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }

    RunResult run(const std::string& name, ErrorMode mode = ErrorMode::StopAtFirst) {
        return in_.run_file((dir_ / name).string(), mode);
    }

    std::string first_error(const RunResult& r) { return r.ok() ? "" : r.errors.front().message; }

    fs::path dir_;
    std::ostringstream out_;
    Interpreter in_{{&out_}};
};

TEST_F(ImportTest, BringsInBindingsRelativeToTheImporter) {
    write("lib/parts.imp", "import \"consts.imp\"\nfn double(v) = v * k\n");
    write("lib/consts.imp", "k = 2\nprint(\"consts loaded\")\n");
    write("main.imp", "import \"lib/parts.imp\"\ndouble(21) + k\n");
    RunResult r = run("main.imp");
    ASSERT_TRUE(r.ok()) << first_error(r);
    EXPECT_EQ(r.value->as_number(), 44.0);
    EXPECT_EQ(out_.str(), "consts loaded\n");
}

TEST_F(ImportTest, EachFileRunsOnceAndDiamondsAreFine) {
    write("base.imp", "print(\"base\")\nr = 1\n");
    write("a.imp", "import \"base.imp\"\nra = r\n");
    write("b.imp", "import \"base.imp\"\nrb = r\n");
    write("main.imp", "import \"a.imp\"\nimport \"b.imp\"\nra + rb + r\n");
    RunResult r = run("main.imp");
    ASSERT_TRUE(r.ok()) << first_error(r);
    EXPECT_EQ(r.value->as_number(), 3.0);
    EXPECT_EQ(out_.str(), "base\n");
}

TEST_F(ImportTest, CyclesAreAnErrorNamingTheCycle) {
    write("a.imp", "import \"b.imp\"\n");
    write("b.imp", "import \"c.imp\"\n");
    write("c.imp", "import \"a.imp\"\n");
    RunResult r = run("a.imp");
    ASSERT_EQ(r.errors.size(), 1u);
    std::string a = (dir_ / "a.imp").string(), b = (dir_ / "b.imp").string(), c = (dir_ / "c.imp").string();
    EXPECT_EQ(r.errors[0].message, "import cycle: " + a + " -> " + b + " -> " + c + " -> " + a);
}

TEST_F(ImportTest, MissingFileIsAnError) {
    write("main.imp", "import \"nope.imp\"\n");
    RunResult r = run("main.imp");
    EXPECT_EQ(first_error(r), "cannot import `" + (dir_ / "nope.imp").string() + "`: no such file or directory");
}

TEST_F(ImportTest, ConflictingNamesAreAnError) {
    write("a.imp", "r = 1\n");
    write("main.imp", "r = 2\nimport \"a.imp\"\n");
    EXPECT_EQ(first_error(run("main.imp")), "importing `" + (dir_ / "a.imp").string() + "` would bind `r` a second time");
    write("main2.imp", "import \"a.imp\"\nr = 3\n");
    EXPECT_EQ(first_error(run("main2.imp")), "`r` is already defined; a name can be bound only once in a file");
}

TEST_F(ImportTest, ErrorsInTheImportedFileAreReportedOnce) {
    write("bad.imp", "a = nope\n");
    write("main.imp", "import \"bad.imp\"\nb = a + missing\n");
    RunResult r = run("main.imp", ErrorMode::KeepGoing);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].message, "unknown name `nope`");
}

TEST_F(ImportTest, SyntaxErrorsInTheImportedFile) {
    write("bad.imp", "a = (\n");
    write("main.imp", "import \"bad.imp\"\n");
    RunResult r = run("main.imp");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].message, "expected an expression, found end of file");
}

TEST_F(ImportTest, AFileThatCannotBeReadIsAnErrorOrItsReasonWhereAsked) {
    const std::string missing = (dir_ / "missing.imp").string();
    const std::string why = "cannot read `" + missing + "`: no such file or directory";
    RunResult r = run("missing.imp");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].message, why);

    std::string unreadable;
    r = in_.run_file(missing, ErrorMode::KeepGoing, &unreadable);
    EXPECT_EQ(unreadable, why);
    EXPECT_TRUE(r.ok());
    EXPECT_TRUE(r.warnings.empty());

    write("main.imp", "1 + 2\n");
    unreadable.clear();
    r = in_.run_file((dir_ / "main.imp").string(), ErrorMode::StopAtFirst, &unreadable);
    EXPECT_TRUE(unreadable.empty());
    ASSERT_TRUE(r.ok()) << first_error(r);
    EXPECT_EQ(r.value->as_number(), 3.0);
}

}  // namespace
}  // namespace imp
