#include <gtest/gtest.h>

#include "source/diagnostic.hpp"

namespace imp {
namespace {

TEST(Diagnostic, RendersLocationLineAndUnderline) {
    SourceMap map;
    FileId f = map.add("shapes.imp", "r = 1\na = sphre(r)\n");
    Diagnostic d = Diagnostic::error({f, 10, 15}, "unknown name `sphre`");
    EXPECT_EQ(render_diagnostic(map, d),
              "shapes.imp:2:5: error: unknown name `sphre`\n"
              " 2 | a = sphre(r)\n"
              "   |     ^~~~~\n");
}

TEST(Diagnostic, InColourTheLabelLocationAndUnderlineArePainted) {
    SourceMap map;
    FileId f = map.add("shapes.imp", "r = 1\na = sphre(r)\n");
    Diagnostic d = Diagnostic::error({f, 10, 15}, "unknown name `sphre`");
    d.notes.push_back(Diagnostic::warning({f, 0, 1}, "defined here"));
    EXPECT_EQ(render_diagnostic(map, d, DiagnosticStyle{true}),
              "\033[1mshapes.imp:2:5:\033[0m \033[1;31merror:\033[0m unknown name `sphre`\n"
              " 2 | a = sphre(r)\n"
              "   | \033[32m    ^~~~~\033[0m\n"
              "\033[1mshapes.imp:1:1:\033[0m \033[1;35mwarning:\033[0m defined here\n"
              " 1 | r = 1\n"
              "   | \033[32m^\033[0m\n");
}

TEST(Diagnostic, EmptySpanAtLineEndGetsACaret) {
    SourceMap map;
    FileId f = map.add("a.imp", "f(1, 2\n");
    Diagnostic d = Diagnostic::error({f, 6, 6}, "expected `)`");
    EXPECT_EQ(render_diagnostic(map, d),
              "a.imp:1:7: error: expected `)`\n"
              " 1 | f(1, 2\n"
              "   |       ^\n");
}

TEST(Diagnostic, WarningsReadLikeErrors) {
    SourceMap map;
    FileId f = map.add("a.imp", "x = 3\n");
    EXPECT_EQ(render_diagnostic(map, Diagnostic::warning({f, 0, 1}, "`x` hides the builtin")),
              "a.imp:1:1: warning: `x` hides the builtin\n"
              " 1 | x = 3\n"
              "   | ^\n");
}

TEST(Diagnostic, NotesFollowWithOrWithoutSource) {
    SourceMap map;
    FileId f = map.add("a.imp", "(1\n");
    Diagnostic d = Diagnostic::error({f, 2, 3}, "expected `)`");
    d.notes.push_back(Diagnostic::note({f, 0, 1}, "opened here"));
    d.notes.push_back(Diagnostic::note(Span{}, "stopped", false));
    EXPECT_EQ(render_diagnostic(map, d),
              "a.imp:1:3: error: expected `)`\n"
              " 1 | (1\n"
              "   |   ^\n"
              "a.imp:1:1: note: opened here\n"
              " 1 | (1\n"
              "   | ^\n"
              "imp: note: stopped\n");
}

TEST(Diagnostic, InvalidBytesAndControlsShowAsReplacementCharacters) {
    SourceMap map;
    FileId f = map.add("a.imp", "a\xFF\x01z");
    Diagnostic d = Diagnostic::error({f, 3, 4}, "x");
    EXPECT_EQ(render_diagnostic(map, d),
              "a.imp:1:4: error: x\n"
              " 1 | a\xEF\xBF\xBD\xEF\xBF\xBDz\n"
              "   |    ^\n");
}

TEST(Diagnostic, LongLinesShowAWindowAroundTheError) {
    SourceMap map;
    std::string line(5000, '(');
    FileId f = map.add("deep.imp", line);
    std::string out = render_diagnostic(map, Diagnostic::error({f, 1000, 1001}, "too deep"));
    EXPECT_NE(out.find("deep.imp:1:1001: error: too deep\n"), std::string::npos);
    EXPECT_LT(out.size(), 400u);
    EXPECT_NE(out.find(" | ..." + std::string(100, '(') + "...\n"), std::string::npos);
    EXPECT_NE(out.find(" |    " + std::string(40, ' ') + "^\n"), std::string::npos);
}

TEST(Diagnostic, TabsKeepTheUnderlineAligned) {
    SourceMap map;
    FileId f = map.add("a.imp", "\tb = c\n");
    std::string out = render_diagnostic(map, Diagnostic::error({f, 5, 6}, "x"));
    EXPECT_NE(out.find(" | \t    ^\n"), std::string::npos);
}

}  // namespace
}  // namespace imp
