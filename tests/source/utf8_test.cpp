#include <gtest/gtest.h>

#include "source/utf8.hpp"

namespace imp {
namespace {

TEST(Utf8, DecodesEachLength) {
    std::string text = "a\u00e9\u20ac\U0001F600";
    Utf8Step s = decode_utf8(text, 0);
    EXPECT_EQ(s.code, U'a');
    EXPECT_EQ(decode_utf8(text, 1).code, U'\u00e9');
    EXPECT_EQ(decode_utf8(text, 1).length, 2u);
    EXPECT_EQ(decode_utf8(text, 3).code, U'\u20ac');
    EXPECT_EQ(decode_utf8(text, 6).code, U'\U0001F600');
    EXPECT_EQ(decode_utf8(text, 6).length, 4u);
    EXPECT_EQ(count_code_points(text), 4u);
}

TEST(Utf8, RejectsOverlongSurrogateAndTruncatedForms) {
    EXPECT_FALSE(decode_utf8("\xC0\x80", 0).valid);          // overlong NUL
    EXPECT_FALSE(decode_utf8("\xED\xA0\x80", 0).valid);      // surrogate
    EXPECT_FALSE(decode_utf8("\xF4\x90\x80\x80", 0).valid);  // past U+10FFFF
    EXPECT_FALSE(decode_utf8("\xE2\x82", 0).valid);          // cut short
    EXPECT_FALSE(decode_utf8("\x80", 0).valid);              // lone continuation
    EXPECT_EQ(decode_utf8("\xE2\x82", 0).length, 1u);
}

TEST(Utf8, EncodeRoundTrips) {
    for (char32_t c : {U'A', U'\u00e9', U'\u20ac', U'\U0001F600'}) {
        std::string s = encode_utf8(c);
        EXPECT_EQ(decode_utf8(s, 0).code, c);
        EXPECT_EQ(decode_utf8(s, 0).length, s.size());
    }
}

TEST(Utf8, FindsTheFirstProblem) {
    EXPECT_FALSE(find_text_problem("a = 1 # caf\u00e9\n"));
    auto bad = find_text_problem("ok\n\xFFzz");
    ASSERT_TRUE(bad);
    EXPECT_EQ(bad->offset, 3u);
    EXPECT_NE(bad->message.find("0xff"), std::string::npos);
    auto nul = find_text_problem(std::string("ab\0c", 4));
    ASSERT_TRUE(nul);
    EXPECT_EQ(nul->offset, 2u);
    EXPECT_NE(nul->message.find("binary"), std::string::npos);
}

}  // namespace
TEST(Utf8, ControlCharactersAreEscapedAndTheRestKept) {
    EXPECT_EQ(escape_control_characters("caf\u00e9 \u2014 ok\t"), "caf\u00e9 \u2014 ok\\x09");
    EXPECT_EQ(escape_control_characters("\x1b[2J\x07\x7f"), "\\x1b[2J\\x07\\x7f");
    EXPECT_EQ(escape_control_characters("a\nb"), "a\\nb");
    EXPECT_EQ(escape_control_characters("\xc2\x9b" "1m"), "\\u009b1m");   // C1 CSI
    EXPECT_EQ(escape_control_characters(std::string("\0\xff", 2)), "\\x00\\xff");
}

}  // namespace imp
