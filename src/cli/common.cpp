#include "cli/common.hpp"

#include "cli/commands.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include <unistd.h>

#include "source/utf8.hpp"

namespace imp::cli {

void print_usage_error(const std::string& message) {
    std::cout.flush();
    std::cerr << "imp: error: " << escape_control_characters(message) << '\n';
}

int check_standard_output(int status) {
    errno = 0;
    std::cout.flush();
    const bool flushed = std::fflush(stdout) == 0;
    const int error_number = errno;   // from whichever flush failed
    if (flushed && !std::ferror(stdout) && std::cout.good()) return status;
    std::cerr << "imp: error: cannot write standard output"
              << (error_number != 0 ? std::string(": ") + std::strerror(error_number) : std::string()) << '\n';
    return status == kExitOk ? kExitScriptError : status;
}

void exit_without_teardown(int status) {
    status = check_standard_output(status);
    std::cerr.flush();
    std::fflush(nullptr);
    std::_Exit(status);
}

namespace {
ColourMode colour_mode = ColourMode::automatic;
}  // namespace

void set_colour_mode(ColourMode mode) { colour_mode = mode; }

DiagnosticStyle diagnostic_style() {
    if (colour_mode != ColourMode::automatic) return {colour_mode == ColourMode::always};
    const char* no_colour = std::getenv("NO_COLOR");
    return {::isatty(STDERR_FILENO) == 1 && (no_colour == nullptr || *no_colour == '\0')};
}

void add_import_option(CLI::App& command, bool& allow_any_import) {
    command.add_flag("--allow-any-import", allow_any_import,
                     "Let imports read files outside the script's folder and $IMP_PATH (absolute paths, ..)");
}

void print_errors(const Interpreter& interpreter, const std::vector<Diagnostic>& errors) {
    std::cout.flush();
    interpreter.render(std::cerr, errors, diagnostic_style());
}

LoadedScript load_script(const std::string& path, ErrorMode mode, bool allow_any_import, std::ostream* out,
                         std::string* errors) {
    LoadedScript loaded;
    InterpreterOptions options;
    options.out = out;
    options.imports = import_policy_from_environment(allow_any_import);
    // Keep-going runs (`imp check`) show each error as soon as it is found.
    const bool streaming = mode == ErrorMode::KeepGoing;
    auto streaming_to = std::make_shared<const Interpreter*>(nullptr);
    if (streaming)
        options.on_diagnostic = [streaming_to](const Diagnostic& d) {
            std::cout.flush();
            (*streaming_to)->render(std::cerr, d, diagnostic_style());
            std::cerr.flush();
        };
    loaded.interpreter = std::make_unique<Interpreter>(options);
    *streaming_to = loaded.interpreter.get();

    std::string unreadable;
    loaded.result = loaded.interpreter->run_file(path, mode, &unreadable);
    if (!unreadable.empty()) {
        print_usage_error(unreadable);
        if (errors) *errors = "imp: error: " + unreadable + "\n";
        loaded.exit_code = kExitUsage;
        return loaded;
    }
    if (!streaming) {
        print_errors(*loaded.interpreter, loaded.result.warnings);
        print_errors(*loaded.interpreter, loaded.result.errors);
    }
    if (errors) {
        std::ostringstream text;
        loaded.interpreter->render(text, loaded.result.errors);
        *errors = text.str();
    }
    loaded.exit_code = loaded.result.ok() ? kExitOk : kExitScriptError;
    return loaded;
}

}  // namespace imp::cli
