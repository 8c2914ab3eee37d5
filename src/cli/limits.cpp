#include "cli/limits.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "eval/interpreter.hpp"

namespace imp::cli {

namespace {

std::optional<double> parse_number(std::string_view text) {
    double v = 0.0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return v;
}

// A whole number of steps, at least one ("1e9" is allowed).
std::optional<std::uint64_t> parse_steps(std::string_view text) {
    auto v = parse_number(text);
    if (!v || !(*v >= 1.0) || *v > 1e19 || std::floor(*v) != *v) return std::nullopt;
    return static_cast<std::uint64_t>(*v);
}

std::string size_problem(std::string_view where, std::string_view text) {
    return fmt::format("{} needs a size in bytes such as 4G, 500M or 2000000000, got `{}`", where, text);
}

std::string steps_problem(std::string_view where, std::string_view text) {
    return fmt::format("{} needs a whole number of steps such as 1e9, got `{}`", where, text);
}

}  // namespace

std::optional<std::size_t> parse_byte_size(std::string_view text) {
    if (!text.empty() && (text.back() == 'B' || text.back() == 'b')) text.remove_suffix(1);
    double scale = 1.0;
    if (!text.empty()) {
        switch (text.back()) {
        case 'k': case 'K': scale = 1e3; break;
        case 'M': scale = 1e6; break;
        case 'G': scale = 1e9; break;
        case 'T': scale = 1e12; break;
        default: break;
        }
        if (scale != 1.0) text.remove_suffix(1);
    }
    auto v = parse_number(text);
    if (!v || !(*v > 0.0)) return std::nullopt;
    double bytes = *v * scale;
    if (!(bytes >= 1.0) || bytes > 1e18) return std::nullopt;
    return static_cast<std::size_t>(bytes);
}

std::optional<std::string> read_limits_from_environment() {
    EvalLimits& limits = default_eval_limits();
    if (const char* text = std::getenv("IMP_MAX_MEMORY"); text && *text) {
        auto bytes = parse_byte_size(text);
        if (!bytes) return size_problem("IMP_MAX_MEMORY", text);
        limits.max_memory = *bytes;
    }
    if (const char* text = std::getenv("IMP_MAX_STEPS"); text && *text) {
        auto steps = parse_steps(text);
        if (!steps) return steps_problem("IMP_MAX_STEPS", text);
        limits.max_steps = *steps;
    }
    return std::nullopt;
}

void add_limit_options(CLI::App& command) {
    command
        .add_option_function<std::string>(
            "--max-steps",
            [](const std::string& text) {
                auto steps = parse_steps(text);
                if (!steps) throw CLI::ValidationError(steps_problem("--max-steps", text));
                default_eval_limits().max_steps = *steps;
            },
            fmt::format("Stop evaluation after N steps (default {}; IMP_MAX_STEPS)", kDefaultMaxSteps))
        ->type_name("N");
    command
        .add_option_function<std::string>(
            "--max-memory",
            [](const std::string& text) {
                auto bytes = parse_byte_size(text);
                if (!bytes) throw CLI::ValidationError(size_problem("--max-memory", text));
                default_eval_limits().max_memory = *bytes;
            },
            "Memory for the script's values and the mesh, e.g. 8G (default 2G; IMP_MAX_MEMORY)")
        ->type_name("SIZE");
}

}  // namespace imp::cli
