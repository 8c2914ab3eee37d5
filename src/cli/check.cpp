// imp check FILE: parse and evaluate a script, report every error, print nothing
// else. Exit status 0 means the script is clean.

#include <memory>
#include <ostream>
#include <streambuf>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/limits.hpp"

namespace imp::cli {

namespace {

// Swallows the script's print output: check reports only errors.
class NullBuffer : public std::streambuf {
protected:
    int overflow(int c) override { return c; }
};

}  // namespace

void add_check_command(CLI::App& app, CommandAction& action) {
    struct CheckOptions {
        std::string file;
        ScriptInputs inputs;
    };
    auto options = std::make_shared<CheckOptions>();
    CLI::App* check = app.add_subcommand("check", "Parse and evaluate a script and report every error");
    add_limit_options(*check);
    check->add_option("FILE", options->file, "The script (- reads standard input)")->required();
    add_script_input_options(*check, options->inputs);
    check->callback([&action, options] {
        action = [options] {
            NullBuffer discard;
            std::ostream quiet(&discard);
            return load_script(options->file, ErrorMode::KeepGoing, options->inputs, &quiet).exit_code;
        };
    });
}

}  // namespace imp::cli
