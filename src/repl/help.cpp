#include "repl/help.hpp"

#include <algorithm>

#include "repl/commands.hpp"

namespace imp {

namespace {

// Lines "  left   right" with the right column aligned.
std::string aligned(const std::vector<std::pair<std::string, std::string>>& rows) {
    std::size_t width = 0;
    for (const auto& [left, right] : rows) width = std::max(width, left.size());
    std::string out;
    for (const auto& [left, right] : rows) {
        out += "  " + left;
        if (!right.empty()) {
            out.append(width + 3 - left.size(), ' ');
            out += right;
        }
        out += '\n';
    }
    return out;
}

std::string builtin_page(const Builtin& b) {
    std::string out = b.signature + "   [" + b.category + "]\n";
    if (!b.doc.empty()) out += "  " + b.doc + "\n";
    if (!b.example.empty()) out += "  example: " + b.example + "\n";
    return out;
}

std::string command_page(const Command& c) {
    std::string out = command_usage(c) + "\n  " + std::string(c.summary) + "\n";
    if (!c.details.empty()) out += "  " + std::string(c.details) + "\n";
    return out;
}

std::string category_page(std::string_view category, const BuiltinRegistry& builtins) {
    std::vector<std::pair<std::string, std::string>> rows;
    for (const Builtin* b : builtins.list(category)) rows.emplace_back(b->signature, first_sentence(b->doc));
    return std::string(category) + ":\n" + aligned(rows);
}

}  // namespace

std::string first_sentence(std::string_view doc) {
    std::size_t end = doc.find(". ");
    if (end == std::string_view::npos) end = doc.size();
    else end += 1;   // keep the full stop
    return std::string(doc.substr(0, end));
}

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
