// Tab completion: which word, and what it may become.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "repl/completion.hpp"
#include "repl_session.hpp"

namespace imp {
namespace {

using Candidates = std::vector<std::string>;

CompletionSources sources() {
    CompletionSources s;
    s.names = {"sphere", "spin", "box", "value", "ball", "if"};
    s.help_topics = {":help", ":at", "shapes"};
    return s;
}

TEST(Completion, IdentifierAtEnd) {
    Completion c = complete_input("a = sph", sources());
    EXPECT_EQ(c.start, 4u);
    EXPECT_EQ(c.candidates, Candidates{"sphere"});
}

TEST(Completion, SeveralCandidatesAreSorted) {
    Completion c = complete_input("b", sources());
    EXPECT_EQ(c.start, 0u);
    EXPECT_EQ(c.candidates, (Candidates{"ball", "box"}));
    EXPECT_EQ(common_prefix(c.candidates), "b");
    EXPECT_EQ(common_prefix({"sphere", "spin"}), "sp");
    EXPECT_EQ(common_prefix({}), "");
}

TEST(Completion, InsideACall) {
    Completion c = complete_input("value(sp", sources());
    EXPECT_EQ(c.start, 6u);
    EXPECT_EQ(c.candidates, (Candidates{"sphere", "spin"}));
}

TEST(Completion, NothingForEmptyWordOrNumber) {
    EXPECT_TRUE(complete_input("", sources()).candidates.empty());
    EXPECT_TRUE(complete_input("1 + ", sources()).candidates.empty());
    EXPECT_TRUE(complete_input("12", sources()).candidates.empty());
}

TEST(Completion, Commands) {
    Completion c = complete_input(":he", sources());
    EXPECT_EQ(c.start, 0u);
    EXPECT_EQ(c.candidates, Candidates{":help"});
    EXPECT_EQ(complete_input(":l", sources()).candidates, (Candidates{":list", ":load"}));
    EXPECT_EQ(complete_input("  :q", sources()).start, 2u);
}

TEST(Completion, HelpTopics) {
    Completion c = complete_input(":help sh", sources());
    EXPECT_EQ(c.start, 6u);
    EXPECT_EQ(c.candidates, Candidates{"shapes"});
    EXPECT_EQ(complete_input(":help :a", sources()).candidates, Candidates{":at"});
    EXPECT_TRUE(complete_input(":help sphere sp", sources()).candidates.empty());
}

TEST(Completion, ArgumentsOfAtAndMeshAreNames) {
    EXPECT_EQ(complete_input(":at bo", sources()).candidates, Candidates{"box"});
    EXPECT_EQ(complete_input(":mesh va", sources()).candidates, Candidates{"value"});
    EXPECT_TRUE(complete_input(":reload x", sources()).candidates.empty());
}

TEST(Completion, FilePaths) {
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / "imp-repl-completion";
    fs::remove_all(dir);
    fs::create_directories(dir / "shapes");
    std::ofstream(dir / "shape.imp") << "";
    std::ofstream(dir / ".hidden.imp") << "";
    EXPECT_EQ(complete_path("sha", dir), (Candidates{"shape.imp", "shapes/"}));
    EXPECT_EQ(complete_path("", dir), (Candidates{"shape.imp", "shapes/"}));
    EXPECT_EQ(complete_path(".h", dir), Candidates{".hidden.imp"});
    EXPECT_EQ(complete_path((dir / "shapes").string() + "/", dir), Candidates{});
    EXPECT_EQ(complete_path((dir / "sh").string(), "/nonexistent"),
              (Candidates{(dir / "shape.imp").string(), (dir / "shapes/").string()}));
    EXPECT_TRUE(complete_path("nope/x", dir).empty());
    fs::remove_all(dir);
}

TEST(Completion, ReplOffersBuiltinsBoundNamesAndKeywords) {
    std::ostringstream out, err;
    ReplOptions options;
    options.out = &out;
    options.err = &err;
    Repl repl(options);
    EXPECT_EQ(repl.complete("fl").candidates, Candidates{"floor"});
    EXPECT_TRUE(repl.complete("my").candidates.empty());
    repl.handle("my_radius = 2");
    EXPECT_EQ(repl.complete("1 + my").candidates, Candidates{"my_radius"});
    EXPECT_EQ(repl.complete("imp").candidates, Candidates{"import"});
    // The keywords are the scanner's, `let` and `for` among them.
    EXPECT_EQ(repl.complete("le").candidates, (Candidates{"len", "length", "let"}));
    EXPECT_EQ(repl.complete("[i fo").candidates, (Candidates{"for", "format"}));
    EXPECT_EQ(repl.complete(":help cla").candidates, Candidates{"clamp"});
    EXPECT_EQ(repl.complete(":help outp").candidates, Candidates{"output"});
}

}  // namespace
}  // namespace imp
