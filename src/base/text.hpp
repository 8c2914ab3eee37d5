#pragma once
// Small text helpers shared by the stages: trimming, and writing a string as the imp
// literal that reads back as it.

#include <string>
#include <string_view>

namespace imp {

// Spaces and tabs: the blanks within one line.
inline constexpr std::string_view kBlanks = " \t";
// The blanks and line breaks.
inline constexpr std::string_view kWhitespace = " \t\r\n";

// `text` without the characters of `spaces` at either end.
std::string_view trim(std::string_view text, std::string_view spaces = kWhitespace);

// The imp string literal holding `text`: in double quotes, with `"`, `\` and line
// breaks escaped.
std::string quoted_literal(std::string_view text);

}  // namespace imp
