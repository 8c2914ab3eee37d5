#pragma once
// What the script fuzz targets share: run fuzzed bytes as a whole script, its print()
// output discarded and imports looked up in a folder that does not exist, and give
// the shape it ends with, if any.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <streambuf>
#include <string>

#include "eval/interpreter.hpp"

namespace imp::fuzz {

// An ostream that keeps nothing.
class NullStream : public std::ostream {
public:
    NullStream() : std::ostream(&buffer_) {}

private:
    struct Discard : std::streambuf {
        int overflow(int c) override { return c == traits_type::eof() ? 0 : c; }
    } buffer_;
};

inline constexpr const char* kNoFolder = "/nonexistent-imp-fuzz-folder";

struct ScriptRun {
    NullStream out;
    std::unique_ptr<Interpreter> interpreter;
    RunResult result;

    // The shape the script ends with, or null.
    const Shape* shape() const {
        if (!result.ok() || !result.value || !result.value->is_shape()) return nullptr;
        return &result.value->as_shape();
    }
};

inline std::unique_ptr<ScriptRun> run_script(const std::uint8_t* data, std::size_t size,
                                             ErrorMode mode = ErrorMode::StopAtFirst) {
    auto run = std::make_unique<ScriptRun>();
    InterpreterOptions options;
    options.out = &run->out;
    run->interpreter = std::make_unique<Interpreter>(options);
    run->result = run->interpreter->run_source(
        "fuzz.imp", std::string(reinterpret_cast<const char*>(data), size), mode, kNoFolder);
    NullStream rendered;
    run->interpreter->render(rendered, run->result.errors);
    run->interpreter->render(rendered, run->result.warnings);
    return run;
}

}  // namespace imp::fuzz
