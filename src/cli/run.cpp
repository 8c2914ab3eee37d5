// imp run FILE: evaluate a script, with its print and assert output.

#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/limits.hpp"

namespace imp::cli {

void add_run_command(CLI::App& app, CommandAction& action) {
    struct RunOptions {
        std::string file;
        ScriptInputs inputs;
    };
    auto options = std::make_shared<RunOptions>();
    CLI::App* run = app.add_subcommand("run", "Evaluate a script, showing its print and assert output");
    add_limit_options(*run);
    run->add_option("FILE", options->file, "The script (- reads standard input)")->required();
    add_script_input_options(*run, options->inputs);
    run->callback([&action, options] {
        action = [options] { return load_script(options->file, ErrorMode::StopAtFirst, options->inputs).exit_code; };
    });
}

}  // namespace imp::cli
