#pragma once
// What the subcommands share: exit codes, loading a script, printing errors.

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "app/script_inputs.hpp"
#include "eval/interpreter.hpp"

namespace imp::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitScriptError = 1;   // the script has errors
inline constexpr int kExitUsage = 2;         // the command line is wrong
inline constexpr int kExitInternalError = 3; // a bug in imp

// Whether diagnostics on standard error are coloured (--diagnostics-color): `auto`
// colours them when standard error is a terminal and NO_COLOR is unset or empty.
enum class ColourMode { automatic, always, never };
void set_colour_mode(ColourMode mode);
DiagnosticStyle diagnostic_style();

// Prints "imp: error: message" to standard error.
void print_usage_error(const std::string& message);
// Prints diagnostics (errors or warnings) to standard error (after flushing standard output, so that a
// script's output and its errors appear in order on a terminal).
void print_errors(const Interpreter& interpreter, const std::vector<Diagnostic>& errors);

// Flushes standard output. Where any of it could not be written (a full disk, a
// closed descriptor), says so and returns a failing status (1 in place of 0), since
// the output is lost; else returns `status`.
int check_standard_output(int status);

// Ends the process with `status` once its output is flushed (and checked, as above), without freeing what it
// holds: a mesh job's script, mesh and threads take milliseconds to take apart piece
// by piece, and the kernel takes the memory back at once anyway. For commands whose
// work is done and whose files are closed.
[[noreturn]] void exit_without_teardown(int status);

struct LoadedScript {
    std::unique_ptr<Interpreter> interpreter;
    RunResult result;
    int exit_code = kExitOk;   // kExitUsage when the file cannot be read
};

// Reads and runs a script ("-" is standard input), printing its warnings and errors.
// Its imports follow the library path $IMP_PATH, and may leave its folder tree only
// with `inputs.allow_any_import`; its parameters take `inputs.settings`, whose names
// are checked against the script's before it runs (a name it does not declare is a
// usage error). With `errors`, the errors are also kept there as printed.
LoadedScript load_script(const std::string& path, ErrorMode mode, const ScriptInputs& inputs,
                         std::ostream* out = nullptr, std::string* errors = nullptr);

}  // namespace imp::cli
