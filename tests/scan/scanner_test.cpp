#include <gtest/gtest.h>

#include "scan/scanner.hpp"

namespace imp {
namespace {

std::vector<Token> lex(const std::string& text) {
    SourceFile file("t.imp", text);
    MemoryCharge memory;
    return scan(file, 0, memory);
}

std::vector<TokenKind> kinds(const std::string& text) {
    std::vector<TokenKind> out;
    for (const Token& t : lex(text)) out.push_back(t.kind);
    return out;
}

using K = TokenKind;

TEST(Scanner, Numbers) {
    auto tokens = lex("1 1.5 .5 2e-3 10E+2 0.25");
    ASSERT_EQ(tokens.size(), 7u);
    double expected[] = {1, 1.5, 0.5, 0.002, 1000, 0.25};
    for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(tokens[i].kind, K::Number);
        EXPECT_DOUBLE_EQ(tokens[i].number, expected[i]);
    }
}

TEST(Scanner, MalformedNumbersAreErrors) {
    auto bad = lex("2e");
    EXPECT_EQ(bad[0].kind, K::Error);
    EXPECT_NE(bad[0].text.find("exponent"), std::string::npos);
    EXPECT_EQ(lex("3abc")[0].kind, K::Error);
    EXPECT_EQ(lex("1e999")[0].kind, K::Error);
}

TEST(Scanner, DotAfterNumberIsAMethodCall) {
    EXPECT_EQ(kinds("2.max(3)"), (std::vector<K>{K::Number, K::Dot, K::Identifier, K::LeftParen, K::Number,
                                                 K::RightParen, K::End}));
}

TEST(Scanner, StringsWithEscapes) {
    auto tokens = lex(R"("a\"b\\c\nd")");
    EXPECT_EQ(tokens[0].kind, K::String);
    EXPECT_EQ(tokens[0].text, "a\"b\\c\nd");
}

TEST(Scanner, BadEscapeAndUnterminatedString) {
    auto tokens = lex(R"("a\qb")");
    EXPECT_EQ(tokens[0].kind, K::Error);
    EXPECT_NE(tokens[0].text.find("unknown escape `\\q`"), std::string::npos);
    EXPECT_EQ(tokens[1].kind, K::String);   // the string itself still ends
    auto open = lex("\"abc\nx");
    EXPECT_EQ(open[0].kind, K::Error);
    EXPECT_NE(open[0].text.find("unterminated"), std::string::npos);
}

TEST(Scanner, KeywordsIdentifiersAndBooleans) {
    EXPECT_EQ(kinds("fn import if then else true false quadric _a1"),
              (std::vector<K>{K::Fn, K::Import, K::If, K::Then, K::Else, K::True, K::False, K::Identifier,
                              K::Identifier, K::End}));
}

TEST(Scanner, LetInAndForAreKeywords) {
    EXPECT_EQ(kinds("let in for letter inside fork"),
              (std::vector<K>{K::Let, K::In, K::For, K::Identifier, K::Identifier, K::Identifier, K::End}));
    std::vector<std::string_view> words = keyword_names();
    EXPECT_EQ(words, (std::vector<std::string_view>{"else", "false", "fn", "for", "if", "import", "in", "let", "then",
                                                    "true"}));
}

TEST(Scanner, PlusPlusJoins) {
    EXPECT_EQ(kinds("a ++ b + c +++ d"),
              (std::vector<K>{K::Identifier, K::PlusPlus, K::Identifier, K::Plus, K::Identifier, K::PlusPlus, K::Plus,
                              K::Identifier, K::End}));
    auto tokens = lex("a = [1] ++\n[2]\n");
    ASSERT_EQ(tokens[6].kind, K::Newline);
    EXPECT_TRUE(tokens[6].soft);
}

TEST(Scanner, ALineThatStartsWithThenElseOrInContinuesTheStatement) {
    // s = if c then NEWLINE(soft) 1 NEWLINE(soft) else 2 NEWLINE(hard)
    auto tokens = lex("s = if c then\n  1\n  else 2\nt");
    ASSERT_EQ(tokens[7].kind, K::Newline);
    EXPECT_TRUE(tokens[7].soft);
    ASSERT_EQ(tokens[10].kind, K::Newline);
    EXPECT_FALSE(tokens[10].soft);
    // Blank and comment lines in between do not matter.
    auto let = lex("v = let a = 1\n\n  # the body\n  in a\n");
    for (std::size_t i : {6u, 7u, 8u}) {
        ASSERT_EQ(let[i].kind, K::Newline) << i;
        EXPECT_TRUE(let[i].soft) << i;
    }
    // A name that only starts like a keyword is a new statement.
    auto name = lex("a = 1\ninside = 2\n");
    EXPECT_FALSE(name[3].soft);
}

TEST(Scanner, OperatorsLongestMatch) {
    EXPECT_EQ(kinds("&& & || | == = != ! <= < >= > + - * / % : ; , ."),
              (std::vector<K>{K::AmpAmp, K::Amp, K::PipePipe, K::Pipe, K::EqualEqual, K::Equal, K::BangEqual,
                              K::Bang, K::LessEqual, K::Less, K::GreaterEqual, K::Greater, K::Plus, K::Minus,
                              K::Star, K::Slash, K::Percent, K::Colon, K::Semicolon, K::Comma, K::Dot, K::End}));
}

TEST(Scanner, CommentsRunToEndOfLine) {
    EXPECT_EQ(kinds("a # b c\nd"), (std::vector<K>{K::Identifier, K::Newline, K::Identifier, K::End}));
}

TEST(Scanner, NewlinesInsideBracketsAreSoft) {
    auto tokens = lex("f(1,\n2)\ng");
    ASSERT_EQ(tokens[4].kind, K::Newline);
    EXPECT_TRUE(tokens[4].soft);
    ASSERT_EQ(tokens[7].kind, K::Newline);
    EXPECT_FALSE(tokens[7].soft);
}

TEST(Scanner, NewlineAfterBinaryOperatorIsSoft) {
    auto tokens = lex("a = 1 +\n2\nb");
    EXPECT_EQ(tokens[4].kind, K::Newline);
    EXPECT_TRUE(tokens[4].soft);
    EXPECT_EQ(tokens[6].kind, K::Newline);
    EXPECT_FALSE(tokens[6].soft);
}

TEST(Scanner, StatementStartInColumnOneEndsAForgottenBracket) {
    auto tokens = lex("a = f(1\nb = 2\n");
    // a = f ( 1 NEWLINE(hard) b = 2 NEWLINE
    ASSERT_EQ(tokens[5].kind, K::Newline);
    EXPECT_FALSE(tokens[5].soft);
    auto indented = lex("a = f(1\n  b = 2)\n");
    EXPECT_TRUE(indented[5].soft);
    auto fn = lex("a = [1,\nfn g() = 1\n");
    EXPECT_FALSE(fn[6].soft);
}

TEST(Scanner, UnexpectedCharactersAreNamed) {
    auto tokens = lex("@ \u00e9 \x01");
    EXPECT_EQ(tokens[0].text, "unexpected character `@`");
    EXPECT_EQ(tokens[1].text, "unexpected character U+00E9");
    EXPECT_EQ(tokens[2].text, "unexpected character U+0001");
}

TEST(Scanner, PowerOperatorsOfOtherLanguagesSuggestPow) {
    auto caret = lex("2 ^ 3");
    ASSERT_EQ(caret[1].kind, K::Error);
    EXPECT_EQ(caret[1].text, "imp has no `^` operator; for a power write pow(2, 3)");
    auto stars = lex("r ** 2.5");
    ASSERT_EQ(stars[1].kind, K::Error);
    EXPECT_EQ(stars[1].text, "imp has no `**` operator; for a power write pow(r, 2.5)");
    EXPECT_EQ(stars[1].span.end - stars[1].span.begin, 2u);
    // Operands that are more than a number or a name get the general form.
    EXPECT_EQ(lex("f(1) ^ 2")[4].text, "imp has no `^` operator; for a power write pow(base, exponent)");
    EXPECT_EQ(lex("2 ^ f(1)")[1].text, "imp has no `^` operator; for a power write pow(base, exponent)");
}

TEST(Scanner, CurlyQuotesAreNamedAndTheStraightStringSuggested) {
    auto tokens = lex("print(\u201chi there\u201d)");
    ASSERT_EQ(tokens.size(), 5u);   // print ( error ) end: the closing quote is no second error
    EXPECT_EQ(tokens[2].kind, K::Error);
    EXPECT_EQ(tokens[2].text, "unexpected character U+201C LEFT DOUBLE QUOTATION MARK; strings take "
                              "straight double quotes: write \"hi there\"");
    EXPECT_EQ(tokens[2].span.begin, 6u);
    EXPECT_EQ(tokens[2].span.end, 6u + 3 + 8 + 3);
    EXPECT_EQ(lex("\u2018a\u2019")[0].text,
              "unexpected character U+2018 LEFT SINGLE QUOTATION MARK; strings take straight double "
              "quotes: write \"a\"");
    // Without a closing quote on the line, only the quote itself is the error.
    auto lone = lex("\u2019s\n\u201d");
    EXPECT_EQ(lone[0].text, "unexpected character U+2019 RIGHT SINGLE QUOTATION MARK; strings take "
                            "straight double quotes `\"`");
    EXPECT_EQ(lone[0].span.end, 3u);
    EXPECT_EQ(lone[3].text, "unexpected character U+201D RIGHT DOUBLE QUOTATION MARK; strings take "
                            "straight double quotes `\"`");
}

TEST(Scanner, SpansPointAtTheText) {
    auto tokens = lex("ab  12.5");
    EXPECT_EQ(tokens[0].span.begin, 0u);
    EXPECT_EQ(tokens[0].span.end, 2u);
    EXPECT_EQ(tokens[1].span.begin, 4u);
    EXPECT_EQ(tokens[1].span.end, 8u);
}

TEST(Scanner, EmptyInputIsJustEnd) { EXPECT_EQ(kinds(""), (std::vector<K>{K::End})); }

}  // namespace
}  // namespace imp
