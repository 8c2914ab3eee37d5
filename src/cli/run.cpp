// imp run FILE: evaluate a script, with its print and assert output.

#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"

namespace imp::cli {

void add_run_command(CLI::App& app, CommandAction& action) {
    auto file = std::make_shared<std::string>();
    CLI::App* run = app.add_subcommand("run", "Evaluate a script, showing its print and assert output");
    run->add_option("FILE", *file, "The script (- reads standard input)")->required();
    run->callback([&action, file] {
        action = [file] { return load_script(*file, ErrorMode::StopAtFirst).exit_code; };
    });
}

}  // namespace imp::cli
