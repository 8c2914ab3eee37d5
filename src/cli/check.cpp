// imp check FILE: parse and evaluate a script, report every error, print nothing
// else. Exit status 0 means the script is clean.

#include <memory>
#include <ostream>
#include <streambuf>

#include "cli/commands.hpp"
#include "cli/common.hpp"

namespace imp::cli {

namespace {

// Swallows the script's print output: check reports only errors.
class NullBuffer : public std::streambuf {
protected:
    int overflow(int c) override { return c; }
};

}  // namespace

void add_check_command(CLI::App& app, CommandAction& action) {
    auto file = std::make_shared<std::string>();
    CLI::App* check = app.add_subcommand("check", "Parse and evaluate a script and report every error");
    check->add_option("FILE", *file, "The script (- reads standard input)")->required();
    check->callback([&action, file] {
        action = [file] {
            NullBuffer discard;
            std::ostream quiet(&discard);
            return load_script(*file, ErrorMode::KeepGoing, &quiet).exit_code;
        };
    });
}

}  // namespace imp::cli
