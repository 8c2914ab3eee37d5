#include <gtest/gtest.h>

#include "source/source.hpp"

namespace imp {
namespace {

TEST(SourceFile, LocationCountsLinesAndCharacters) {
    SourceFile f("a.imp", "ab\nc\u00e9d\n\nx");
    EXPECT_EQ(f.line_count(), 4u);
    EXPECT_EQ(f.location(0).line, 1u);
    EXPECT_EQ(f.location(0).column, 1u);
    EXPECT_EQ(f.location(1).column, 2u);
    // Line 2 is "c\u00e9d": the 'd' is byte 3 of the line but its 3rd character.
    LineCol d = f.location(3 + 3);
    EXPECT_EQ(d.line, 2u);
    EXPECT_EQ(d.column, 3u);
    EXPECT_EQ(f.location(static_cast<std::uint32_t>(f.text().size()) - 1).line, 4u);
}

TEST(SourceFile, LineTextDropsLineBreaks) {
    SourceFile f("a.imp", "first\r\nsecond\nthird");
    EXPECT_EQ(f.line_text(1), "first");
    EXPECT_EQ(f.line_text(2), "second");
    EXPECT_EQ(f.line_text(3), "third");
}

TEST(SourceFile, OffsetPastTheEndIsClamped) {
    SourceFile f("a.imp", "abc");
    LineCol at = f.location(100);
    EXPECT_EQ(at.line, 1u);
    EXPECT_EQ(at.column, 4u);
}

TEST(SourceMap, IdsIndexFiles) {
    SourceMap map;
    FileId a = map.add("a.imp", "1");
    FileId b = map.add("b.imp", "2");
    EXPECT_NE(a, b);
    EXPECT_EQ(map.file(b).name(), "b.imp");
    EXPECT_EQ(map.size(), 2u);
}

TEST(Span, CoverJoinsRanges) {
    Span s = Span::cover({0, 4, 6}, {0, 1, 2});
    EXPECT_EQ(s.begin, 1u);
    EXPECT_EQ(s.end, 6u);
    Span only = Span::cover(Span{}, {0, 3, 5});
    EXPECT_EQ(only.begin, 3u);
}

}  // namespace
}  // namespace imp
