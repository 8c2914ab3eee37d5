#pragma once
// Where the REPL keeps its history: $IMP_HISTORY when set (an empty value turns
// history off), else ~/.imp_history, else (no $HOME) nowhere.

#include <cstddef>
#include <filesystem>
#include <optional>

namespace imp {

// The most entries kept; older ones are dropped when the file is saved.
inline constexpr std::size_t kHistorySize = 1000;

// Looks the variables up through `getenv_fn`, so tests need not touch the process
// environment; the default reads the real one.
using GetEnv = const char* (*)(const char*);
std::optional<std::filesystem::path> history_path(GetEnv getenv_fn = nullptr);

}  // namespace imp
