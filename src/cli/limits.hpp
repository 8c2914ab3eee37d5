#pragma once
// The limits on what a script may spend (steps of evaluation, memory of its values
// and of a mesh): from IMP_MAX_STEPS and IMP_MAX_MEMORY in the environment, then from
// --max-steps and --max-memory, into default_eval_limits().

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

namespace imp::cli {

// "4G", "500M", "64k", "1.5G", "3000000000" (bytes; k, M, G and T are powers of
// 1000, a trailing B is allowed). Null for anything else.
std::optional<std::size_t> parse_byte_size(std::string_view text);

// Reads the environment's limits; returns a message when one is malformed.
std::optional<std::string> read_limits_from_environment();

// Declares --max-steps and --max-memory on a subcommand.
void add_limit_options(CLI::App& command);

}  // namespace imp::cli
