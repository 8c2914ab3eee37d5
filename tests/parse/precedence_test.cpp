// The precedence table, case by case, highest first:
//   1 postfix (call, index, method)  2 unary - !  3 * / %  4 + -  5 &  6 |
//   7 comparisons  8 &&  9 ||

#include <gtest/gtest.h>

#include "parse_helpers.hpp"

namespace imp {
namespace {

using testing::sexpr;

TEST(Precedence, TheIssueExample) { EXPECT_EQ(sexpr("a | b & c - d"), "(| a (& b (- c d)))"); }

TEST(Precedence, PostfixBindsTighterThanUnary) {
    EXPECT_EQ(sexpr("-f(x)"), "(- (call f x))");
    EXPECT_EQ(sexpr("-v[0]"), "(- (index v 0))");
    EXPECT_EQ(sexpr("!a.g()"), "(! (method g a))");
    EXPECT_EQ(sexpr("-2.abs()"), "(- (method abs 2))");
}

TEST(Precedence, UnaryBindsTighterThanMultiplicative) {
    EXPECT_EQ(sexpr("-a * b"), "(* (- a) b)");
    EXPECT_EQ(sexpr("a * -b"), "(* a (- b))");
    EXPECT_EQ(sexpr("!a && b"), "(&& (! a) b)");
    EXPECT_EQ(sexpr("- - a"), "(- (- a))");
}

TEST(Precedence, MultiplicativeOverAdditive) {
    EXPECT_EQ(sexpr("a + b * c"), "(+ a (* b c))");
    EXPECT_EQ(sexpr("a - b / c"), "(- a (/ b c))");
    EXPECT_EQ(sexpr("a % b + c"), "(+ (% a b) c)");
}

TEST(Precedence, AdditiveOverIntersection) {
    EXPECT_EQ(sexpr("a & b + c"), "(& a (+ b c))");
    EXPECT_EQ(sexpr("a - b & c"), "(& (- a b) c)");
}

TEST(Precedence, IntersectionOverUnion) {
    EXPECT_EQ(sexpr("a | b & c"), "(| a (& b c))");
    EXPECT_EQ(sexpr("a & b | c"), "(| (& a b) c)");
}

TEST(Precedence, UnionOverComparison) {
    EXPECT_EQ(sexpr("a | b == c"), "(== (| a b) c)");
    EXPECT_EQ(sexpr("a < b | c"), "(< a (| b c))");
}

TEST(Precedence, ComparisonOverAnd) {
    EXPECT_EQ(sexpr("a < b && c >= d"), "(&& (< a b) (>= c d))");
    EXPECT_EQ(sexpr("a != b && c"), "(&& (!= a b) c)");
}

TEST(Precedence, AndOverOr) {
    EXPECT_EQ(sexpr("a || b && c"), "(|| a (&& b c))");
    EXPECT_EQ(sexpr("a && b || c"), "(|| (&& a b) c)");
}

TEST(Precedence, BinaryOperatorsAreLeftAssociative) {
    EXPECT_EQ(sexpr("a - b - c"), "(- (- a b) c)");
    EXPECT_EQ(sexpr("a / b / c"), "(/ (/ a b) c)");
    EXPECT_EQ(sexpr("a | b | c"), "(| (| a b) c)");
    EXPECT_EQ(sexpr("a & b & c"), "(& (& a b) c)");
    EXPECT_EQ(sexpr("a || b || c"), "(|| (|| a b) c)");
}

TEST(Precedence, ComparisonsDoNotChain) {
    EXPECT_EQ(sexpr("a < b < c"), "error: comparisons do not chain; write `a < b && b < c` instead");
    EXPECT_EQ(sexpr("(a < b) == c"), "(== (< a b) c)");
}

TEST(Precedence, ParenthesesOverride) {
    EXPECT_EQ(sexpr("(a | b) & c"), "(& (| a b) c)");
    EXPECT_EQ(sexpr("(a + b) * c"), "(* (+ a b) c)");
}

TEST(Precedence, PostfixChainsLeftToRight) {
    EXPECT_EQ(sexpr("f(1)(2)[0]"), "(index (call (call f 1) 2) 0)");
    EXPECT_EQ(sexpr("a.f(b).g(c)"), "(method g (method f a b) c)");
}

TEST(Precedence, IfExtendsAsFarAsPossible) {
    EXPECT_EQ(sexpr("if c then a else b + 1"), "(if c a (+ b 1))");
    EXPECT_EQ(sexpr("1 + if c then a else b"), "(+ 1 (if c a b))");
    EXPECT_EQ(sexpr("if a then if b then 1 else 2 else 3"), "(if a (if b 1 2) 3)");
}

}  // namespace
}  // namespace imp
