// Command-line words, :at's point forms, history entries and the history file's place.

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include <unistd.h>

#include "repl/history_file.hpp"
#include "repl/repl.hpp"
#include "repl/words.hpp"

namespace imp {
namespace {

using Words = std::vector<std::string>;

TEST(Words, TrimAndSplit) {
    EXPECT_EQ(trim("  a b \t"), "a b");
    EXPECT_EQ(split_words("  out.glb --resolution  64 "), (Words{"out.glb", "--resolution", "64"}));
    EXPECT_EQ(split_words("'my file.glb' \"x y\"z"), (Words{"my file.glb", "x yz"}));
    EXPECT_TRUE(split_words("   ").empty());
    auto [name, rest] = split_first_word("  :at  s 1 2 3 ");
    EXPECT_EQ(name, ":at");
    EXPECT_EQ(rest, "s 1 2 3");
    EXPECT_EQ(join_lines({"[1,", "2]"}), "[1,\n2]");
}

TEST(Words, PointAsThreeWords) {
    PointSplit s = split_point("a | b  1 -2.5 r/2");
    EXPECT_EQ(s.shape, "a | b");
    EXPECT_EQ(s.point, (Words{"1", "-2.5", "r/2"}));
}

TEST(Words, PointAsVector) {
    PointSplit s = split_point("f(x, [1, 2]) [0, [1][0], 2]");
    EXPECT_EQ(s.shape, "f(x, [1, 2])");
    EXPECT_EQ(s.point, Words{"[0, [1][0], 2]"});
}

TEST(Words, PointMissing) {
    EXPECT_TRUE(split_point("a 1 2").shape.empty());
    EXPECT_TRUE(split_point("[1, 2, 3]").shape.empty());
    EXPECT_TRUE(split_point("a 1 2]").point.empty());
    EXPECT_TRUE(split_point("").point.empty());
}

TEST(History, MultiLineInputIsOneEntry) {
    EXPECT_EQ(history_entries({"[1,", "  2]"}), Words{"[1, 2]"});
    EXPECT_EQ(history_entries({"f(", "1,", "2", ")"}), Words{"f(1, 2)"});
    EXPECT_EQ(history_entries({"a = 1"}), Words{"a = 1"});
}

TEST(History, CommentsKeepLinesApart) {
    // Joined, the comment would swallow the second line.
    EXPECT_EQ(history_entries({"[1, # one", "2]"}), (Words{"[1, # one", "2]"}));
    // A # inside a string is not a comment.
    EXPECT_EQ(history_entries({"[\"#\",", "2]"}), Words{"[\"#\", 2]"});
}

const char* fake_env(const char* name, const char* history, const char* home) {
    if (std::strcmp(name, "IMP_HISTORY") == 0) return history;
    if (std::strcmp(name, "HOME") == 0) return home;
    return nullptr;
}

TEST(HistoryFile, HomeByDefault) {
    auto path = history_path([](const char* n) { return fake_env(n, nullptr, "/home/ada"); });
    ASSERT_TRUE(path);
    EXPECT_EQ(*path, std::filesystem::path("/home/ada/.imp_history"));
}

TEST(HistoryFile, OverrideAndOff) {
    auto path = history_path([](const char* n) { return fake_env(n, "/tmp/h", "/home/ada"); });
    ASSERT_TRUE(path);
    EXPECT_EQ(*path, std::filesystem::path("/tmp/h"));
    EXPECT_FALSE(history_path([](const char* n) { return fake_env(n, "", "/home/ada"); }));
    EXPECT_FALSE(history_path([](const char* n) { return fake_env(n, nullptr, nullptr); }));
}

TEST(SplitMesh, ExpressionFileAndOptions) {
    MeshSplit s = split_mesh("f(a, [1, 2]) | b  out.GLB --bounds \"-1,-1,-1,1,1,1\" -q");
    EXPECT_EQ(s.shape, "f(a, [1, 2]) | b");
    EXPECT_EQ(s.file, "out.GLB");
    EXPECT_EQ(s.options, (std::vector<std::string>{"--bounds", "-1,-1,-1,1,1,1", "-q"}));
}

TEST(SplitMesh, NoFileAndMinusSigns) {
    MeshSplit s = split_mesh("a - b --resolution 8");
    EXPECT_EQ(s.shape, "a - b");
    EXPECT_EQ(s.file, "");
    EXPECT_EQ(s.options, (std::vector<std::string>{"--resolution", "8"}));
    // Options inside brackets belong to the expression; a file name alone is a shape.
    EXPECT_EQ(split_mesh("f([-1, --x]) 'my part.obj'").file, "my part.obj");
    EXPECT_EQ(split_mesh("f([-1, --x]) 'my part.obj'").shape, "f([-1, --x])");
    EXPECT_EQ(split_mesh("ball.glb").shape, "ball.glb");
    EXPECT_TRUE(split_mesh("  ").shape.empty());
}

class HistoryFileProblem : public testing::Test {
protected:
    std::filesystem::path dir_ = std::filesystem::temp_directory_path() /
                                 ("imp-history-test-" + std::to_string(::getpid()));
    void SetUp() override { std::filesystem::create_directories(dir_); }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::filesystem::path write(const std::string& name, const std::string& text) {
        std::ofstream(dir_ / name, std::ios::binary) << text;
        return dir_ / name;
    }
};

TEST_F(HistoryFileProblem, HistoryFilesAndMissingOnesAreUsed) {
    EXPECT_FALSE(history_file_problem(dir_ / "missing"));
    EXPECT_FALSE(history_file_problem(write("empty", "")));
    EXPECT_FALSE(history_file_problem(write("h", "_HiStOrY_V2_\nsphere(1)\n")));
}

TEST_F(HistoryFileProblem, AnythingElseIsLeftAlone) {
    EXPECT_EQ(history_file_problem(write("notes.txt", "my notes\n")),
              "is not a history file (it does not start with _HiStOrY_V2_)");
    EXPECT_EQ(history_file_problem(write("big", "_HiStOrY_V2_\n" + std::string(kMaxHistoryFileBytes, 'x'))),
              "is larger than a history file (over 4 MiB)");
    EXPECT_EQ(history_file_problem(dir_), "is not a regular file");
    EXPECT_EQ(history_file_problem("/dev/zero"), "is not a regular file");
    EXPECT_EQ(history_file_problem("/dev/null"), "is not a regular file");
}

}  // namespace
}  // namespace imp
