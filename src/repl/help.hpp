#pragma once
// The text of :help: the overview (every command, then every builtin grouped by
// category with its signature and its doc), and the page of one topic: a builtin, a
// command or a category. Long descriptions wrap at 80 columns, never cut.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "eval/builtin_registry.hpp"

namespace imp {

std::string help_overview(const BuiltinRegistry& builtins);

// The page for `topic` (a builtin name, a command with or without its colon, or a
// category), or none when there is no such topic.
std::optional<std::string> help_page(std::string_view topic, const BuiltinRegistry& builtins);

// Every topic help_page knows: builtins, commands (with their colon) and categories.
std::vector<std::string> help_topics(const BuiltinRegistry& builtins);

}  // namespace imp
