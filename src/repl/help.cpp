#include "repl/help.hpp"

#include <algorithm>

#include "repl/commands.hpp"

namespace imp {

namespace {

constexpr std::size_t kWidth = 80;   // columns the text is wrapped to

// `text` in lines of at most `width` columns where its words allow, broken at spaces;
// lines after the first start with `indent` spaces.
std::string wrapped(std::string_view text, std::size_t indent, std::size_t width) {
    std::string out;
    std::size_t line = 0;   // columns on the current line
    while (!text.empty()) {
        const std::size_t space = text.find(' ');
        const std::string_view word = text.substr(0, space);
        text = space == std::string_view::npos ? std::string_view() : text.substr(space + 1);
        if (word.empty()) continue;
        if (line > 0 && line + 1 + word.size() > width) {
            out += '\n';
            out.append(indent, ' ');
            line = 0;
        } else if (line > 0) {
            out += ' ';
            ++line;
        }
        out += word;
        line += word.size();
    }
    return out;
}

// Lines "  left   right" with the right column aligned and wrapped beneath itself (or,
// where the left column leaves too little room, beneath the left column).
std::string aligned(const std::vector<std::pair<std::string, std::string>>& rows) {
    std::size_t width = 0;
    for (const auto& [left, right] : rows) width = std::max(width, left.size());
    const std::size_t column = 2 + width + 3;
    std::string out;
    for (const auto& [left, right] : rows) {
        out += "  " + left;
        if (!right.empty()) {
            if (column + 40 <= kWidth) {
                out.append(column - 2 - left.size(), ' ');
                out += wrapped(right, column, kWidth - column);
            } else {
                out += "\n      " + wrapped(right, 6, kWidth - 6);
            }
        }
        out += '\n';
    }
    return out;
}

std::string builtin_page(const Builtin& b) {
    std::string out = b.signature + "   [" + b.category + "]\n";
    if (!b.doc.empty()) out += "  " + wrapped(b.doc, 2, kWidth - 2) + "\n";
    if (!b.example.empty()) out += "  example: " + b.example + "\n";
    return out;
}

std::string command_page(const Command& c) {
    std::string out = command_usage(c) + "\n  " + wrapped(c.summary, 2, kWidth - 2) + "\n";
    if (!c.details.empty()) out += "  " + wrapped(c.details, 2, kWidth - 2) + "\n";
    return out;
}

std::string category_page(std::string_view category, const BuiltinRegistry& builtins) {
    std::vector<std::pair<std::string, std::string>> rows;
    for (const Builtin* b : builtins.list(category)) rows.emplace_back(b->signature, b->doc);
    return std::string(category) + ":\n" + aligned(rows);
}

}  // namespace

std::string help_overview(const BuiltinRegistry& builtins) {
    std::vector<std::pair<std::string, std::string>> rows;
    for (const Command& c : commands()) rows.emplace_back(command_usage(c), std::string(c.summary));
    std::string out = "Commands:\n" + aligned(rows);
    out += "\nType a statement (`a = sphere(1)`) or an expression (`value(a, [2, 0, 0])`).\n";
    out += "Brackets left open continue on the next line. :help NAME explains one builtin.\n";
    for (const std::string& category : builtins.categories()) out += "\n" + category_page(category, builtins);
    return out;
}

std::optional<std::string> help_page(std::string_view topic, const BuiltinRegistry& builtins) {
    bool colon = topic.starts_with(':');
    std::string_view name = colon ? topic.substr(1) : topic;
    if (name.empty()) return std::nullopt;
    std::string out;
    if (!colon) {
        if (const Builtin* b = builtins.find(name)) out += builtin_page(*b);
        auto categories = builtins.categories();
        if (std::find(categories.begin(), categories.end(), name) != categories.end()) {
            if (!out.empty()) out += "\n";
            out += category_page(name, builtins);
        }
    }
    for (const Command& c : commands()) {
        if (c.name != name) continue;
        if (!out.empty()) out += "\n";
        out += command_page(c);
    }
    if (out.empty()) return std::nullopt;
    return out;
}

std::vector<std::string> help_topics(const BuiltinRegistry& builtins) {
    std::vector<std::string> topics;
    for (const Builtin* b : builtins.list()) topics.push_back(b->name);
    for (const Command& c : commands()) topics.push_back(":" + std::string(c.name));
    for (const std::string& category : builtins.categories()) topics.push_back(category);
    return topics;
}

}  // namespace imp
