#include "repl/completion.hpp"

#include <algorithm>
#include <system_error>

#include "base/text.hpp"
#include "repl/commands.hpp"

namespace imp {

namespace {

std::vector<std::string> matching(std::string_view prefix, const std::vector<std::string>& pool) {
    std::vector<std::string> out;
    for (const std::string& s : pool)
        if (s.starts_with(prefix)) out.push_back(s);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

// The identifier that ends at the cursor.
Completion complete_identifier(std::string_view text, const std::vector<std::string>& pool) {
    std::size_t start = text.size();
    while (start > 0 && is_name_char(text[start - 1])) --start;
    Completion c{start, {}};
    std::string_view word = text.substr(start);
    // A number such as 12 is not the start of a name.
    if (word.empty() || (word[0] >= '0' && word[0] <= '9')) return c;
    c.candidates = matching(word, pool);
    return c;
}

// The whitespace-separated words of a command line, with where each begins.
struct Word {
    std::size_t begin;
    std::string_view text;
};
std::vector<Word> split_words(std::string_view text) {
    std::vector<Word> words;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && text[i] == ' ') ++i;
        if (i >= text.size()) break;
        std::size_t b = i;
        while (i < text.size() && text[i] != ' ') ++i;
        words.push_back({b, text.substr(b, i - b)});
    }
    return words;
}

Completion complete_command_line(std::string_view text, const CompletionSources& sources) {
    std::vector<Word> words = split_words(text);
    bool at_new_word = text.empty() || text.back() == ' ';
    // Still typing the command's own name.
    if (words.size() == 1 && !at_new_word) {
        std::vector<std::string> names;
        for (const Command& c : commands()) names.push_back(":" + std::string(c.name));
        return {0, matching(words[0].text, names)};
    }
    CommandLookup lookup = find_command(words[0].text.substr(1));
    if (!lookup.command) return {text.size(), {}};
    std::size_t argument = at_new_word ? words.size() - 1 : words.size() - 2;   // 0-based
    std::size_t start = at_new_word ? text.size() : words.back().begin;
    std::string_view word = text.substr(start);

    switch (lookup.command->argument_kind) {
    case ArgumentKind::None:
        return {start, {}};
    case ArgumentKind::Topic: {
        if (argument > 0) return {start, {}};
        std::vector<std::string> pool = sources.help_topics;
        pool.insert(pool.end(), sources.names.begin(), sources.names.end());
        return {start, matching(word, pool)};
    }
    case ArgumentKind::File:
        if (argument > 0) return {start, {}};
        return {start, complete_path(word)};
    case ArgumentKind::MeshArguments:
        if (argument == 1) return {start, complete_path(word)};
        if (argument > 1) return {start, {}};
        return complete_identifier(text, sources.names);
    case ArgumentKind::Name:
    case ArgumentKind::Expression:
        return complete_identifier(text, sources.names);
    }
    return {start, {}};
}

}  // namespace

Completion complete_input(std::string_view before_cursor, const CompletionSources& sources) {
    std::size_t lead = 0;
    while (lead < before_cursor.size() && before_cursor[lead] == ' ') ++lead;
    std::string_view text = before_cursor.substr(lead);
    Completion c = text.starts_with(':') ? complete_command_line(text, sources)
                                         : complete_identifier(text, sources.names);
    c.start += lead;
    return c;
}

std::string common_prefix(const std::vector<std::string>& candidates) {
    if (candidates.empty()) return "";
    std::string prefix = candidates.front();
    for (const std::string& s : candidates) {
        std::size_t n = 0;
        while (n < prefix.size() && n < s.size() && prefix[n] == s[n]) ++n;
        prefix.resize(n);
    }
    return prefix;
}

std::vector<std::string> complete_path(std::string_view partial, const std::filesystem::path& base) {
    std::string text(partial);
    std::size_t slash = text.rfind('/');
    std::string folder_text = slash == std::string::npos ? "" : text.substr(0, slash + 1);
    std::string stem = slash == std::string::npos ? text : text.substr(slash + 1);
    std::filesystem::path folder = folder_text.empty() ? base
                                   : folder_text.front() == '/' ? std::filesystem::path(folder_text)
                                                                 : base / folder_text;
    std::vector<std::string> out;
    std::error_code ec;
    std::filesystem::directory_iterator it(folder, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
        std::string name = it->path().filename().string();
        if (!name.starts_with(stem)) continue;
        // Hidden files only when asked for with a leading dot.
        if (name.starts_with('.') && !stem.starts_with('.')) continue;
        std::error_code dir_ec;
        bool is_dir = it->is_directory(dir_ec);
        out.push_back(folder_text + name + (is_dir ? "/" : ""));
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace imp
