#pragma once
// Where the REPL keeps its history: $IMP_HISTORY when set (an empty value turns
// history off), else ~/.imp_history, else (no $HOME) nowhere.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace imp {

// The most entries kept; older ones are dropped when the file is saved.
inline constexpr std::size_t kHistorySize = 1000;

// Looks the variables up through `getenv_fn`, so tests need not touch the process
// environment; the default reads the real one.
using GetEnv = const char* (*)(const char*);
std::optional<std::filesystem::path> history_path(GetEnv getenv_fn = nullptr);

// The largest history file read or rewritten: far above kHistorySize entries.
inline constexpr std::uintmax_t kMaxHistoryFileBytes = 4u << 20;

// Why `path` must be left alone, or nothing where the REPL may load and rewrite it:
// it is missing (and will be created) or a regular file no larger than
// kMaxHistoryFileBytes that is empty or starts with libedit's header line. Anything
// else (a device, a folder, some other file named by mistake) is never truncated.
std::optional<std::string> history_file_problem(const std::filesystem::path& path);

}  // namespace imp
