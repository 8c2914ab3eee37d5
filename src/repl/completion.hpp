#pragma once
// Tab completion: given the text before the cursor, which word is being typed and
// what it could become. Commands complete after a leading colon, file names after
// :load (and :mesh's output), help topics after :help, and otherwise identifiers
// complete to builtins, bound names and keywords.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace imp {

struct CompletionSources {
    std::vector<std::string> names;         // builtins, bound names, keywords
    std::vector<std::string> help_topics;   // what :help accepts besides names
};

struct Completion {
    std::size_t start = 0;                // where the word being completed begins
    std::vector<std::string> candidates;  // full replacements for that word, sorted, unique
};

Completion complete_input(std::string_view before_cursor, const CompletionSources& sources);

// The longest prefix all candidates share ("" for none).
std::string common_prefix(const std::vector<std::string>& candidates);

// Entries of the folder named by `partial` (relative to `base`) that start with its
// last part; folders end with '/'. Returned as `partial` completed.
std::vector<std::string> complete_path(std::string_view partial,
                                       const std::filesystem::path& base = ".");

}  // namespace imp
