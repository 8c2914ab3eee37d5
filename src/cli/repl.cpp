// imp repl [FILE]: the interactive session (src/repl), with :mesh running the same
// option parser and mesh job as `imp mesh`.

#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "repl/run_repl.hpp"

namespace imp::cli {

void add_repl_command(CLI::App& app, CommandAction& action) {
    auto file = std::make_shared<std::string>();
    CLI::App* repl = app.add_subcommand("repl", "Explore shapes interactively: statements, expressions and commands");
    repl->add_option("FILE", *file, "A script to load first; its bindings join the session");
    repl->callback([&action, file] {
        action = [file] {
            ReplLaunch launch;
            if (!file->empty()) launch.file = *file;
            launch.greeting = std::string("imp ") + IMP_VERSION +
                              ". Type :help for commands and builtins, :quit or Ctrl-D to leave.";
            return run_repl(launch);
        };
    });
}

}  // namespace imp::cli
