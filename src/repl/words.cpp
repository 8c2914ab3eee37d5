#include "repl/words.hpp"

namespace imp {

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
}  // namespace

std::string_view trim(std::string_view text) {
    while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
    while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
    return text;
}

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

}  // namespace imp
