#include "repl/words.hpp"

#include <algorithm>

namespace imp {

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
}  // namespace

std::string join_lines(const std::vector<std::string>& lines) {
    std::string out;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (i) out += '\n';
        out += lines[i];
    }
    return out;
}

std::pair<std::string_view, std::string_view> split_first_word(std::string_view text) {
    text = trim(text);
    std::size_t end = 0;
    while (end < text.size() && !is_space(text[end])) ++end;
    return {text.substr(0, end), trim(text.substr(end))};
}

std::vector<std::string> split_words(std::string_view text) {
    std::vector<std::string> words;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && is_space(text[i])) ++i;
        if (i >= text.size()) break;
        std::string word;
        while (i < text.size() && !is_space(text[i])) {
            char c = text[i++];
            if (c == '"' || c == '\'') {
                while (i < text.size() && text[i] != c) word += text[i++];
                if (i < text.size()) ++i;   // the closing quote
            } else {
                word += c;
            }
        }
        words.push_back(std::move(word));
    }
    return words;
}

PointSplit split_point(std::string_view text) {
    text = trim(text);
    PointSplit split;
    if (text.ends_with(']')) {
        // The bracket that opens the final vector.
        int depth = 0;
        for (std::size_t i = text.size(); i-- > 0;) {
            if (text[i] == ']') ++depth;
            else if (text[i] == '[' && --depth == 0) {
                std::string_view shape = trim(text.substr(0, i));
                if (shape.empty()) return {};
                split.shape = std::string(shape);
                split.point.emplace_back(text.substr(i));
                return split;
            }
        }
        return {};
    }
    // The last three words are the coordinates.
    std::size_t end = text.size();
    for (int k = 0; k < 3; ++k) {
        std::size_t word_end = end;
        while (word_end > 0 && is_space(text[word_end - 1])) --word_end;
        std::size_t begin = word_end;
        while (begin > 0 && !is_space(text[begin - 1])) --begin;
        if (begin == word_end) return {};
        split.point.insert(split.point.begin(), std::string(text.substr(begin, word_end - begin)));
        end = begin;
    }
    std::string_view shape = trim(text.substr(0, end));
    if (shape.empty()) return {};
    split.shape = std::string(shape);
    return split;
}

namespace {

// NAME.EXT with no call in it: imp writes a method with its call (a.f(b)), so a
// word such as out.glb or part.xyz can only be a file name.
bool names_file(std::string_view word) {
    if (word.find_first_of("()[]") != std::string_view::npos) return false;
    const std::size_t dot = word.rfind('.');
    if (dot == std::string_view::npos || dot == 0 || dot + 1 == word.size()) return false;
    const std::string_view ext = word.substr(dot + 1);
    const auto letter = [](char c) { return (c | 0x20) >= 'a' && (c | 0x20) <= 'z'; };
    if (!letter(ext.front())) return false;   // 1.5 is a number
    return std::all_of(ext.begin(), ext.end(), [&](char c) { return letter(c) || (c >= '0' && c <= '9'); });
}

}  // namespace

MeshSplit split_mesh(std::string_view text) {
    text = trim(text);
    MeshSplit split;
    // Where the options start: the first word outside brackets and quotes that is one.
    std::size_t options = text.size(), last_word = 0;
    int depth = 0;
    char quote = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quote) {
            if (c == quote) quote = 0;
            continue;
        }
        if (c == '"' || c == '\'') quote = c;
        else if (c == '(' || c == '[') ++depth;
        else if (c == ')' || c == ']') --depth;
        const bool word_start = i == 0 || is_space(text[i - 1]);
        if (!word_start || depth != 0 || is_space(c)) continue;
        // An option: "--name", or "-x" as imp mesh's short options are written.
        const char next = i + 1 < text.size() ? static_cast<char>(text[i + 1] | 0x20) : '\0';
        const bool option = c == '-' && (text.substr(i).starts_with("--") || (next >= 'a' && next <= 'z'));
        if (option) {
            options = i;
            break;
        }
        last_word = i;
    }
    split.options = split_words(text.substr(options));
    std::string_view head = trim(text.substr(0, options));
    if (last_word > 0 && last_word < head.size()) {
        const std::string_view word = head.substr(last_word);
        const bool quoted = word.front() == '"' || word.front() == '\'';
        if (quoted || names_file(word)) {
            split.file = split_words(word).front();
            head = trim(head.substr(0, last_word));
        }
    }
    split.shape = std::string(head);
    return split;
}

}  // namespace imp
