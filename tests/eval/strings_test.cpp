// Strings from values: str, format (placeholders and specs) and join, and how
// numbers are written.

#include <gtest/gtest.h>

#include "eval/format_text.hpp"
#include "eval_helpers.hpp"

namespace imp {
namespace {

using testing::errors_of;
using testing::eval;
using testing::output_of;

TEST(Numbers, ShortestRoundTripDigitsWrittenOutInFull) {
    EXPECT_EQ(format_number(100000), "100000");
    EXPECT_EQ(format_number(1e7), "10000000");
    EXPECT_EQ(format_number(123456789012345680.0), "1.2345678901234568e+17");
    EXPECT_EQ(format_number(1e15), "1000000000000000");
    EXPECT_EQ(format_number(1e16), "1e+16");
    EXPECT_EQ(format_number(0.0001), "0.0001");
    EXPECT_EQ(format_number(0.00001), "1e-05");
    EXPECT_EQ(format_number(-2.5e-7), "-2.5e-07");
    EXPECT_EQ(format_number(1.0 / 3.0), "0.3333333333333333");
    EXPECT_EQ(format_number(5e-324), "5e-324");
    EXPECT_EQ(format_number(1.7976931348623157e308), "1.7976931348623157e+308");
}

TEST(Str, IsHowPrintWritesAValue) {
    EXPECT_EQ(eval("str(0.1 + 0.2)"), "0.30000000000000004");
    EXPECT_EQ(eval("str(42) ++ \" mm\""), "42 mm");
    EXPECT_EQ(eval("str(\"a\")"), "a");
    EXPECT_EQ(eval("str([1, \"a\", true])"), "[1, \"a\", true]");
    EXPECT_EQ(eval("str(sphere(1))"), "sphere shape, 11 nodes, bounds [[-1, -1, -1], [1, 1, 1]]");
    EXPECT_EQ(eval("len(str(1 / 3))"), "18");
}

TEST(Format, Placeholders) {
    EXPECT_EQ(eval("format(\"{} holes, {} mm\", 6, 2.5)"), "6 holes, 2.5 mm");
    EXPECT_EQ(eval("format(\"{1} before {0}, {1} again\", \"a\", \"b\")"), "b before a, b again");
    EXPECT_EQ(eval("format(\"{{}} {}\", [1, 2])"), "{} [1, 2]");
    EXPECT_EQ(eval("format(\"no placeholders\")"), "no placeholders");
    EXPECT_EQ(eval("format(\"{}\", 0.1 + 0.2)"), "0.30000000000000004");
    EXPECT_EQ(eval("format(\"{}\", \"é\")"), "é");
}

TEST(Format, NumberSpecs) {
    EXPECT_EQ(eval("format(\"{:.3f}\", pi)"), "3.142");
    EXPECT_EQ(eval("format(\"{:.0f}\", 2.5)"), "2");
    EXPECT_EQ(eval("format(\"{:f}\", 1)"), "1.000000");
    EXPECT_EQ(eval("format(\"{:.2e}\", 12345.678)"), "1.23e+04");
    EXPECT_EQ(eval("format(\"{:.3g}\", 0.000123456)"), "0.000123");
    EXPECT_EQ(eval("format(\"{:.3}\", 1234.5)"), "1.23e+03");
    EXPECT_EQ(eval("format(\"{:.1%}\", 0.256)"), "25.6%");
    EXPECT_EQ(eval("format(\"{:+}\", 3)"), "+3");
    EXPECT_EQ(eval("format(\"{:+.1f} {: .1f}\", -1, 1)"), "-1.0  1.0");
    EXPECT_EQ(eval("format(\"{:08.3f}\", -3.14159)"), "-003.142");
    EXPECT_EQ(eval("format(\"{:.2f}\", 1 / 0)"), "inf");
    EXPECT_EQ(eval("format(\"{:.1f}\", [1, 2.25, [1 / 3]])"), "[1.0, 2.2, [0.3]]");
}

TEST(Format, WidthAndAlignment) {
    EXPECT_EQ(eval("format(\"|{:6}|{:6}|\", 42, \"ab\")"), "|    42|ab    |");
    EXPECT_EQ(eval("format(\"|{:<6}|{:>6}|{:^6}|\", 42, \"ab\", \"mid\")"), "|42    |    ab| mid  |");
    EXPECT_EQ(eval("format(\"|{:*^7}|\", \"é\")"), "|***é***|");
    EXPECT_EQ(eval("format(\"|{:>8.2f}|\", 3.14159)"), "|    3.14|");
    EXPECT_EQ(eval("format(\"|{:2}|\", \"long\")"), "|long|");
}

TEST(Format, Errors) {
    auto message = [](const std::string& pattern, std::vector<Value> values = {}) {
        auto r = format_text(pattern, values);
        return std::holds_alternative<FormatProblem>(r) ? std::get<FormatProblem>(r).message : "ok";
    };
    EXPECT_EQ(message("{"), "a `{` in the format string has no `}` after it; write `{{` for a brace itself");
    EXPECT_EQ(message("a}b"), "a `}` in the format string has no `{` before it; write `}}` for a brace itself");
    EXPECT_EQ(message("{}"), "the format string has more placeholders than the 0 values after it");
    EXPECT_EQ(message("{} {}", {Value::number(1)}), "the format string has more placeholders than the 1 value after it");
    EXPECT_EQ(message("{}", {Value::number(1), Value::number(2)}),
              "value 1 is not used: the format string has 1 placeholder for 2 values");
    EXPECT_EQ(message("{0} {}", {Value::number(1), Value::number(2)}),
              "the format string mixes `{}` with numbered placeholders such as `{0}`; use one kind");
    EXPECT_EQ(message("{2}", {Value::number(1)}),
              "`{2}` asks for value 2, but 1 value comes after the format string (they count from 0)");
    EXPECT_EQ(message("{a}", {Value::number(1)}),
              "`{a}` is not a placeholder: inside the braces come a value number (or nothing), then `:` and a spec, "
              "as in `{}`, `{1}` or `{:.3f}`");
    EXPECT_EQ(message("{:d}", {Value::number(1)}),
              "`{:d}` is not a format spec imp knows: after `:` come [[fill]align][sign][0][width][.precision][type], "
              "with the types f, e, g and %, as in `{:.3f}` or `{:>8}`");
    EXPECT_EQ(message("{:.f}", {Value::number(1)}),
              "`{:.f}` has a `.` without a precision after it; write, say, `{:.3f}` for 3 decimals");
    EXPECT_EQ(message("{:.101f}", {Value::number(1)}), "the precision in `{:.101f}` is more than 100");
    EXPECT_EQ(message("{:99999}", {Value::number(1)}), "the width in `{:99999}` is more than 10000");
    EXPECT_EQ(message("{:.2f}", {Value::string("a")}), "`{:.2f}` formats a number, but value 0 is a string");
    EXPECT_EQ(message("{:+}", {Value::boolean(true)}), "`{:+}` formats a number, but value 0 is a bool");
}

TEST(Format, ErrorsPointAtTheFormatStringOrTheValue) {
    EXPECT_EQ(errors_of("s = format(\"{:.2f}\", \"x\")\n"),
              "t.imp:1:22: error: `format`: `{:.2f}` formats a number, but value 0 is a string\n"
              " 1 | s = format(\"{:.2f}\", \"x\")\n"
              "   |                      ^~~\n");
    EXPECT_EQ(errors_of("s = format(\"{} {}\", 1)\n"),
              "t.imp:1:12: error: `format`: the format string has more placeholders than the 1 value after it\n"
              " 1 | s = format(\"{} {}\", 1)\n"
              "   |            ^~~~~~~\n");
}

TEST(Join, WritesItemsWithASeparator) {
    EXPECT_EQ(eval("join([1, 2.5, \"x\"], \", \")"), "1, 2.5, x");
    EXPECT_EQ(eval("join([\"a\", \"b\"])"), "ab");
    EXPECT_EQ(eval("join([], \"-\")"), "");
    EXPECT_EQ(eval("join([format(\"{:.1f}\", v) for v in [1, 2]], \" \")"), "1.0 2.0");
}

TEST(PrintAndAssert, TakeFormattedText) {
    EXPECT_EQ(output_of("print(format(\"r = {:.2f}\", 1 / 3))"), "r = 0.33\n");
    EXPECT_EQ(eval("assert(false, format(\"{} holes is too few\", 2))"), "error: assertion failed: 2 holes is too few");
    EXPECT_EQ(eval("assert(false, [1, 2])"), "error: assertion failed: [1, 2]");
}

}  // namespace
}  // namespace imp
