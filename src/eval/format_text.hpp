#pragma once
// The text of `format(pattern, values...)`: each placeholder in the pattern is
// replaced by a value, as in Python and {fmt}.
//
//   {}         the next value, as str() writes it (numbers in shortest round-trip form)
//   {1}        value 1 (counting from 0); a pattern numbers all its placeholders or none
//   {:SPEC}    with a spec: [[fill]align][sign][0][width][.precision][type]
//                align  < left, > right, ^ centre, in `width` characters
//                sign   + for a sign on every number, space for a space before positive ones
//                0      pad numbers with zeros after the sign
//                type   f fixed (6 decimals unless .precision), e exponent, g general,
//                       % percent (times 100, fixed); with .precision alone, general
//   {{ }}      a brace itself
//
// Number specs apply to each number of a vector of numbers too:
// format("{:.1f}", [1, 2.25]) is "[1.0, 2.2]" (rounding half to even, as printf does).

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "eval/value.hpp"

namespace imp {

struct FormatProblem {
    std::string message;
    std::optional<std::size_t> value;   // the value it is about, if one
};

// The formatted text, or what is wrong with the pattern or a value. Throws
// LimitExceeded when the text would pass the memory budget.
std::variant<std::string, FormatProblem> format_text(std::string_view pattern, const std::vector<Value>& values);

}  // namespace imp
