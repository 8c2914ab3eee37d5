// imp repl [FILE]: the interactive session (src/repl). Its :mesh runs the same
// option parser and mesh job as `imp mesh`.

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/limits.hpp"
#include "app/mesh_job.hpp"
#include "app/mesh_request.hpp"
#include "repl/interrupt.hpp"
#include "repl/run_repl.hpp"
#include "source/utf8.hpp"

namespace imp::cli {

namespace {

// :mesh SHAPE [OUT] [options]: `arguments` are the words after SHAPE. OUT is what
// `imp mesh` takes as -o OUT; a first word that is an option (`--help`, `-o x.glb`)
// means OUT was left out and the options say everything.
int mesh_from_repl(const Shape& shape, const std::vector<std::string>& arguments, std::ostream& out,
                   std::ostream& err) {
    MeshRequest request;
    MeshOptionText text;
    CLI::App app{"Mesh a shape of the session and write it, with the options of `imp mesh`.", ":mesh SHAPE [OUT]"};
    add_mesh_options(app, request, text);

    std::vector<std::string> words;
    if (!arguments.empty() && !arguments.front().starts_with('-')) {
        words = {"-o", arguments.front()};
        words.insert(words.end(), arguments.begin() + 1, arguments.end());
    } else {
        words = arguments;
    }
    std::reverse(words.begin(), words.end());   // CLI11 takes the last word first
    try {
        app.parse(words);
    } catch (const CLI::CallForHelp&) {
        out << app.help();
        return kExitOk;
    } catch (const CLI::ParseError& e) {
        err << "error: " << escape_control_characters(e.what()) << '\n';
        return kExitUsage;
    }
    if (!request.shape_name.empty()) {
        err << "error: --shape has no meaning here: :mesh takes the shape as its first word\n";
        return kExitUsage;
    }
    try {
        finish_mesh_request(request, text);
        request.max_memory = default_eval_limits().max_memory;
    } catch (const std::invalid_argument& e) {
        err << "error: " << escape_control_characters(e.what()) << '\n';
        return kExitUsage;
    }
    request.cancel = &interrupt_requested();   // Ctrl-C while it runs (the REPL catches it)
    int status = run_mesh_job(shape, request, out, err);
    if (status == kExitOk && !request.quiet) out << "wrote " << request.output << '\n';
    return status;
}

}  // namespace

void add_repl_command(CLI::App& app, CommandAction& action) {
    struct ReplCommand {
        std::string file;
        bool allow_any_import = false;
    };
    auto options = std::make_shared<ReplCommand>();
    CLI::App* repl = app.add_subcommand("repl", "Explore shapes interactively: statements, expressions and commands");
    add_limit_options(*repl);
    repl->add_option("FILE", options->file, "A script to load first; its bindings join the session");
    add_import_option(*repl, options->allow_any_import);
    repl->callback([&action, options] {
        action = [options] {
            ReplLaunch launch;
            if (!options->file.empty()) launch.file = options->file;
            launch.allow_any_import = options->allow_any_import;
            launch.mesh = mesh_from_repl;
            launch.diagnostics = diagnostic_style();
            launch.greeting = std::string("imp ") + IMP_VERSION +
                              ". Type :help for commands and builtins, :quit or Ctrl-D to leave.";
            return run_repl(launch);
        };
    });
}

}  // namespace imp::cli
