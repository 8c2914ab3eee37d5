// Trimming and imp string literals.

#include "base/text.hpp"

#include <gtest/gtest.h>

namespace imp {
namespace {

TEST(Text, TrimDropsBlanksAndLineBreaksAtBothEnds) {
    EXPECT_EQ(trim(" \t\r\n a \t b\n\r\t "), "a \t b");
    EXPECT_EQ(trim("ab"), "ab");
    EXPECT_EQ(trim(""), "");
    const std::string_view blank = " \t\n";
    EXPECT_TRUE(trim(blank).empty());
    EXPECT_EQ(trim(blank).data(), blank.data() + blank.size());   // still inside the text
}

TEST(Text, TrimDropsOnlyTheCharactersItIsGiven) {
    EXPECT_EQ(trim(" 1.5\n\t", kBlanks), "1.5\n");
    EXPECT_EQ(trim("\n 2 ", kBlanks), "\n 2");
    EXPECT_EQ(trim("xxyxx", "x"), "y");
}

TEST(Text, QuotedLiteralEscapesQuotesBackslashesAndLineBreaks) {
    EXPECT_EQ(quoted_literal("plain"), "\"plain\"");
    EXPECT_EQ(quoted_literal("say \"hi\""), R"("say \"hi\"")");
    EXPECT_EQ(quoted_literal("C:\\parts\\a.imp"), R"("C:\\parts\\a.imp")");
    EXPECT_EQ(quoted_literal("two\nlines\ttab"), "\"two\\nlines\ttab\"");
    EXPECT_EQ(quoted_literal(""), "\"\"");
}

TEST(Names, FollowTheScannersRule) {
    EXPECT_TRUE(is_name("radius"));
    EXPECT_TRUE(is_name("_r2"));
    EXPECT_TRUE(is_name("R"));
    EXPECT_FALSE(is_name(""));
    EXPECT_FALSE(is_name("2r"));
    EXPECT_FALSE(is_name("plate-length"));
    EXPECT_FALSE(is_name("é"));
    EXPECT_TRUE(is_name_char('7'));
    EXPECT_FALSE(is_name_start('7'));
}

}  // namespace
}  // namespace imp
