// imp eval [FILE] -e EXPR...: evaluate each expression in the script's scope (or
// an empty one) and print each value on a line of its own.

#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/limits.hpp"

namespace imp::cli {

namespace {

struct EvalOptions {
    std::string file;
    std::vector<std::string> expressions;
    ScriptInputs inputs;
};

int run_eval(const EvalOptions& options) {
    std::unique_ptr<Interpreter> interpreter;
    ModuleId module;
    if (!options.file.empty()) {
        LoadedScript loaded = load_script(options.file, ErrorMode::StopAtFirst, options.inputs);
        if (loaded.exit_code != kExitOk) return loaded.exit_code;
        interpreter = std::move(loaded.interpreter);
        module = loaded.result.module;
    } else {
        if (!options.inputs.settings.empty()) {
            print_usage_error("-D sets a parameter of a script: give the script's FILE before -e");
            return kExitUsage;
        }
        InterpreterOptions interpreter_options;
        interpreter_options.imports = import_policy_from_environment(options.inputs.allow_any_import);
        interpreter = std::make_unique<Interpreter>(interpreter_options);
        module = interpreter->new_module("<eval>");
    }

    int status = kExitOk;
    const std::size_t count = options.expressions.size();
    for (std::size_t i = 0; i < count; ++i) {
        std::string name = count == 1 ? "<expr>" : "<expr " + std::to_string(i + 1) + ">";
        EvalResult result = interpreter->evaluate(module, name, options.expressions[i]);
        if (result.ok()) {
            std::cout << display_value(*result.value) << '\n' << std::flush;
        } else {
            print_errors(*interpreter, result.errors);
            status = kExitScriptError;
        }
    }
    return status;
}

}  // namespace

void add_eval_command(CLI::App& app, CommandAction& action) {
    auto options = std::make_shared<EvalOptions>();
    CLI::App* eval = app.add_subcommand("eval", "Evaluate expressions, in a script's scope or an empty one");
    add_limit_options(*eval);
    eval->add_option("FILE", options->file, "A script whose bindings the expressions may use (- reads standard input)");
    // One word per -e, verbatim: CLI11 would otherwise read `[1, 2]` as a list of two
    // values and let one -e swallow the words after it.
    eval->add_option("-e,--expr", options->expressions, "An expression to evaluate (repeatable)")
        ->required()
        ->allow_extra_args(false);
    add_script_input_options(*eval, options->inputs);
    eval->callback([&action, options] { action = [options] { return run_eval(*options); }; });
}

}  // namespace imp::cli
