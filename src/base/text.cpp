#include "base/text.hpp"

#include <algorithm>

namespace imp {

std::string_view trim(std::string_view text, std::string_view spaces) {
    const std::size_t first = text.find_first_not_of(spaces);
    if (first == std::string_view::npos) return text.substr(text.size());   // empty, at the end
    return text.substr(first, text.find_last_not_of(spaces) - first + 1);
}

std::string quoted_literal(std::string_view text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"') out += "\\\"";
        else if (c == '\\') out += "\\\\";
        else if (c == '\n') out += "\\n";
        else out += c;
    }
    return out + "\"";
}

bool is_name(std::string_view text) {
    return !text.empty() && is_name_start(text.front()) &&
           std::all_of(text.begin(), text.end(), [](char c) { return is_name_char(c); });
}

}  // namespace imp
