#pragma once
// The subcommands of `imp`. Each lives in its own file and has one function that
// adds it to the app: it declares the subcommand's arguments and, through the
// subcommand's callback, sets `action` to the work to do. main() runs the action
// after parsing, on a thread with a large stack, and exits with what it returns.
//
// To add a subcommand: write src/cli/NAME.cpp defining add_NAME_command, declare
// it here, list it in kCommands in main.cpp and add the file to CMakeLists.txt.

#include <functional>

#include <CLI/CLI.hpp>

namespace imp {
struct ScriptInputs;
}

namespace imp::cli {

using CommandAction = std::function<int()>;
using AddCommand = void (*)(CLI::App& app, CommandAction& action);

// --allow-any-import on `command`: imports may then read any regular file.
void add_import_option(CLI::App& command, bool& allow_any_import);
// --allow-any-import and -D NAME=VALUE (repeatable) for a command that runs a script.
void add_script_input_options(CLI::App& command, ScriptInputs& inputs);

void add_run_command(CLI::App& app, CommandAction& action);
void add_check_command(CLI::App& app, CommandAction& action);
void add_eval_command(CLI::App& app, CommandAction& action);
void add_mesh_command(CLI::App& app, CommandAction& action);
void add_repl_command(CLI::App& app, CommandAction& action);
void add_view_command(CLI::App& app, CommandAction& action);
void add_params_command(CLI::App& app, CommandAction& action);

}  // namespace imp::cli
