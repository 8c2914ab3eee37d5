// imp: the command-line entry point. Parses the command line with CLI11 and runs
// the chosen subcommand. Exit status: 0 success, 1 errors in the script, 2 misuse
// of the command line.

#include <exception>
#include <iostream>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "eval/stack.hpp"
#include "source/suggest.hpp"

namespace {

using namespace imp::cli;

// Every subcommand, in the order `imp --help` lists them.
constexpr AddCommand kCommands[] = {
    add_run_command,
    add_check_command,
    add_mesh_command,
    add_eval_command,
    add_repl_command,
};

// "unknown command `rn`; did you mean `run`?" for a first word that names no
// subcommand (CLI11 would only say that a subcommand is required).
std::optional<std::string> unknown_command(CLI::App& app, int argc, char** argv) {
    if (argc < 2 || argv[1][0] == '-') return std::nullopt;
    std::string word = argv[1];
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
        if (sub->get_name() == word) return std::nullopt;
        names.push_back(sub->get_name());
    }
    std::string message = "unknown command `" + word + "`";
    if (auto near = imp::nearest_name(word, names)) return message + "; did you mean `" + *near + "`?";
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    return message + "; the commands are " + list;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"imp: an implicit-modeling language. Scripts describe solids as implicit fields.", "imp"};
    app.set_version_flag("--version", std::string("imp ") + IMP_VERSION);
    app.require_subcommand(1);
    app.fallthrough(false);

    CommandAction action;
    for (AddCommand add : kCommands) add(app, action);

    if (auto message = unknown_command(app, argc, argv)) {
        print_usage_error(*message);
        std::cerr << "Run `imp --help` for usage.\n";
        return kExitUsage;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        print_usage_error(e.what());
        std::cerr << "Run `imp --help` for usage.\n";
        return kExitUsage;
    }

    try {
        // Deeply recursive scripts need a deep stack; the interpreter's own limits
        // stop them long before this one runs out.
        return imp::run_with_large_stack(action);
    } catch (const std::bad_alloc&) {
        std::cerr << "imp: error: out of memory\n";
    } catch (const std::exception&) {
        std::cerr << "imp: error: internal error (please report it)\n";
    }
    return kExitScriptError;
}
