// imp: the command-line entry point. Parses the command line with CLI11 and runs
// the chosen subcommand. Exit status: 0 success, 1 errors in the script or its
// input, 2 misuse of the command line, 3 an internal error (a bug in imp).

#include <algorithm>
#include <cctype>
#include <exception>
#include <iostream>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/limits.hpp"
#include "eval/stack.hpp"
#include "source/suggest.hpp"

namespace {

using namespace imp::cli;

// Every subcommand, in the order `imp --help` lists them.
constexpr AddCommand kCommands[] = {
    add_run_command,
    add_check_command,
    add_mesh_command,
    add_view_command,
    add_eval_command,
    add_params_command,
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

// "unknown option `--resolutoin` for `imp mesh`; did you mean `--resolution`?" for the
// first word on the command line that looks like an option and names none of the
// subcommand's (CLI11 only lists the words it did not expect).
std::optional<std::string> unknown_option(CLI::App& app, int argc, char** argv) {
    if (argc < 2) return std::nullopt;
    CLI::App* sub = nullptr;
    for (CLI::App* s : app.get_subcommands([](const CLI::App*) { return true; }))
        if (s->get_name() == argv[1]) sub = s;
    if (!sub) return std::nullopt;
    std::vector<std::string> long_names, short_names;   // one letter is too short to guess from
    for (const CLI::Option* o : sub->get_options()) {
        for (const std::string& n : o->get_lnames()) long_names.push_back("--" + n);
        for (const std::string& n : o->get_snames()) short_names.push_back("-" + n);
    }
    for (int i = 2; i < argc; ++i) {
        const std::string word = argv[i];
        // Not an option: a lone -, a negative number, or an option's own value.
        if (word.size() < 2 || word[0] != '-' || std::isdigit(static_cast<unsigned char>(word[1])) || word[1] == '.')
            continue;
        const std::string name = word.substr(0, word.find('='));
        if (std::find(long_names.begin(), long_names.end(), name) != long_names.end() ||
            std::find(short_names.begin(), short_names.end(), name) != short_names.end())
            continue;
        return "unknown option `" + name + "` for `imp " + sub->get_name() + "`" + imp::did_you_mean(name, long_names);
    }
    return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"imp: an implicit-modeling language. Scripts describe solids as implicit fields.", "imp"};
    app.set_version_flag("--version", std::string("imp ") + IMP_VERSION);
    app.require_subcommand(1);
    app.fallthrough(false);

    CommandAction action;
    for (AddCommand add : kCommands) add(app, action);
    std::string colour = "auto";
    for (CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
        sub->add_option("--diagnostics-color", colour,
                        "Colour errors and warnings: auto (on a terminal, unless NO_COLOR is set), always or never")
            ->check(CLI::IsMember({"auto", "always", "never"}))
            ->capture_default_str();

    if (auto message = read_limits_from_environment()) {
        print_usage_error(*message);
        return kExitUsage;
    }
    if (auto message = unknown_command(app, argc, argv)) {
        print_usage_error(*message);
        std::cerr << "Run `imp --help` for usage.\n";
        return kExitUsage;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return check_standard_output(app.exit(e));
    } catch (const CLI::CallForAllHelp& e) {
        return check_standard_output(app.exit(e));
    } catch (const CLI::CallForVersion& e) {
        return check_standard_output(app.exit(e));
    } catch (const CLI::ExtrasError& e) {
        print_usage_error(unknown_option(app, argc, argv).value_or(e.what()));
        std::cerr << "Run `imp " << argv[1] << " --help` for usage.\n";
        return kExitUsage;
    } catch (const CLI::ParseError& e) {
        print_usage_error(e.what());
        std::cerr << "Run `imp --help` for usage.\n";
        return kExitUsage;
    }

    set_colour_mode(colour == "always" ? ColourMode::always : colour == "never" ? ColourMode::never : ColourMode::automatic);
    try {
        // Deeply recursive scripts need a deep stack; the interpreter's own limits
        // stop them long before this one runs out.
        return check_standard_output(imp::run_with_large_stack(action));
    } catch (const std::bad_alloc&) {
        std::cerr << "imp: error: out of memory\n";
        return kExitScriptError;
    } catch (const std::exception& e) {
        std::cerr << "imp: internal error: " << e.what()
                  << "\nThis is a bug in imp. Please report it, with the script and the command line.\n";
    }
    return kExitInternalError;
}
