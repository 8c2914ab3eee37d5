#include "repl/run_repl.hpp"

#include <unistd.h>

#include <iostream>

#include "repl/edit_line_reader.hpp"
#include "repl/history_file.hpp"
#include "repl/stream_line_reader.hpp"
#include "source/read_file.hpp"
#include "source/utf8.hpp"

namespace imp {

int run_repl(const ReplLaunch& launch) {
    if (launch.file && *launch.file == "-") {
        std::cerr << "imp: error: `imp repl` reads its inputs from standard input, so FILE cannot be `-`\n";
        return 2;
    }
    if (launch.file) {
        // A file that is not there is a mistake on the command line, not in a script.
        FileContents contents = read_source_file(*launch.file);
        if (!contents.text) {
            std::cerr << "imp: error: cannot read `" << escape_control_characters(*launch.file) << "`: " << contents.error
                      << '\n';
            return 2;
        }
    }
    ReplOptions options;
    options.mesh = launch.mesh;
    options.greeting = launch.greeting;
    options.diagnostics = launch.diagnostics;
    options.imports = import_policy_from_environment(launch.allow_any_import);
    Repl repl(std::move(options));
    // A script with errors still opens the session (without its bindings), so that
    // the errors can be looked into.
    if (launch.file) repl.load(*launch.file);

    if (!isatty(STDIN_FILENO)) {
        StreamLineReader reader(std::cin);
        return repl.run(reader);
    }
    std::optional<std::filesystem::path> history = history_path();
    if (history) {
        if (auto problem = history_file_problem(*history)) {
            std::cerr << "imp: warning: history is off: `" << escape_control_characters(history->string()) << "` "
                      << *problem
                      << "; it is left as it is\n";
            history.reset();
        }
    }
    EditLineReader reader(
        "imp", [&repl](std::string_view before_cursor) { return repl.complete(before_cursor); }, std::move(history));
    return repl.run(reader);
}

}  // namespace imp
