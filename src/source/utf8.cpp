#include "source/utf8.hpp"

#include <fmt/format.h>

namespace imp {

Utf8Step decode_utf8(std::string_view text, std::size_t pos) {
    auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    unsigned char lead = byte(pos);
    if (lead < 0x80) return {lead, 1, true};

    std::size_t length;
    char32_t code;
    char32_t min;
    if ((lead & 0xE0) == 0xC0) { length = 2; code = lead & 0x1F; min = 0x80; }
    else if ((lead & 0xF0) == 0xE0) { length = 3; code = lead & 0x0F; min = 0x800; }
    else if ((lead & 0xF8) == 0xF0) { length = 4; code = lead & 0x07; min = 0x10000; }
    else return {0, 1, false};

    if (pos + length > text.size()) return {0, 1, false};
    for (std::size_t i = 1; i < length; ++i) {
        unsigned char c = byte(pos + i);
        if ((c & 0xC0) != 0x80) return {0, 1, false};
        code = (code << 6) | (c & 0x3F);
    }
    // Overlong forms, UTF-16 surrogates and values past Unicode are all invalid.
    if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
        return {0, 1, false};
    return {code, length, true};
}

std::size_t count_code_points(std::string_view text) {
    std::size_t count = 0;
    for (std::size_t pos = 0; pos < text.size(); pos += decode_utf8(text, pos).length) ++count;
    return count;
}

std::string encode_utf8(char32_t code) {
    std::string out;
    if (code < 0x80) {
        out += static_cast<char>(code);
    } else if (code < 0x800) {
        out += static_cast<char>(0xC0 | (code >> 6));
        out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
        out += static_cast<char>(0xE0 | (code >> 12));
        out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (code >> 18));
        out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (code & 0x3F));
    }
    return out;
}

std::string escape_control_characters(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t pos = 0; pos < text.size();) {
        Utf8Step step = decode_utf8(text, pos);
        if (!step.valid) {
            out += fmt::format("\\x{:02x}", static_cast<unsigned char>(text[pos]));
        } else if (step.code == '\n') {
            out += "\\n";
        } else if (step.code < 0x20 || step.code == 0x7F) {
            out += fmt::format("\\x{:02x}", static_cast<unsigned>(step.code));
        } else if (step.code >= 0x80 && step.code < 0xA0) {
            out += fmt::format("\\u{:04x}", static_cast<unsigned>(step.code));
        } else {
            out.append(text.substr(pos, step.length));
        }
        pos += step.length;
    }
    return out;
}

std::optional<TextProblem> find_text_problem(std::string_view text) {
    for (std::size_t pos = 0; pos < text.size();) {
        Utf8Step step = decode_utf8(text, pos);
        if (!step.valid)
            return TextProblem{pos, fmt::format("invalid UTF-8 (byte 0x{:02x}); imp source must be "
                                                "UTF-8 text",
                                                static_cast<unsigned char>(text[pos]))};
        if (step.code == 0)
            return TextProblem{pos, "NUL byte in source; this looks like a binary file, not an "
                                    "imp script"};
        pos += step.length;
    }
    return std::nullopt;
}

}  // namespace imp
