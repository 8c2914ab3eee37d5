#pragma once
// Small text helpers shared by the stages: trimming, names, and writing a string as the
// imp literal that reads back as it.

#include <string>
#include <string_view>

namespace imp {

// Spaces and tabs: the blanks within one line.
inline constexpr std::string_view kBlanks = " \t";
// The blanks and line breaks.
inline constexpr std::string_view kWhitespace = " \t\r\n";

// `text` without the characters of `spaces` at either end.
std::string_view trim(std::string_view text, std::string_view spaces = kWhitespace);

// The characters of an imp name: it starts with a letter or `_`, then letters, digits
// and `_` (the scanner's rule, which completion and the builtin table follow).
inline constexpr bool is_digit(char c) { return c >= '0' && c <= '9'; }
inline constexpr bool is_name_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
inline constexpr bool is_name_char(char c) { return is_name_start(c) || is_digit(c); }
// Whether all of `text` is one name.
bool is_name(std::string_view text);

// The imp string literal holding `text`: in double quotes, with `"`, `\` and line
// breaks escaped.
std::string quoted_literal(std::string_view text);

}  // namespace imp
