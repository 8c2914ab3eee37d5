#pragma once
// UTF-8 decoding with one rule everywhere: a byte that does not start a valid,
// shortest-form sequence is one invalid character of its own. Columns, the source
// checker and the error printer all agree because they all step with decode_utf8.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace imp {

struct Utf8Step {
    char32_t code = 0;         // the code point (meaningless when !valid)
    std::size_t length = 1;    // bytes consumed, at least 1
    bool valid = true;
};

Utf8Step decode_utf8(std::string_view text, std::size_t pos);
std::size_t count_code_points(std::string_view text);
std::string encode_utf8(char32_t code);

// `text` safe to show on a terminal: control characters (C0, DEL, C1) become
// escapes such as `\x1b`, `\n` or `\u009b`, and bytes that are not UTF-8 become
// `\xff`, so that a script's strings cannot move the cursor, change colours or ring
// the bell inside an error message. Everything else is kept as it is.
std::string escape_control_characters(std::string_view text);

// Why a file cannot be source text: invalid UTF-8 or a NUL byte (binary data).
struct TextProblem {
    std::size_t offset;
    std::string message;
};
std::optional<TextProblem> find_text_problem(std::string_view text);

}  // namespace imp
