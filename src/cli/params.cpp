// imp params FILE: the script's parameters (`param NAME = ...`), with their values,
// ranges, choices and descriptions: as a table, or as JSON for tools and the viewer.

#include <iostream>
#include <memory>
#include <ostream>
#include <streambuf>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/limits.hpp"
#include "cli/parameters_json.hpp"

namespace imp::cli {

namespace {

class NullBuffer : public std::streambuf {
protected:
    int overflow(int c) override { return c; }
};

std::string limits_text(const ScriptParameter& p) {
    std::string out;
    if (p.min) out += "min " + format_number(*p.min);
    if (p.max) out += (out.empty() ? "max " : ", max ") + format_number(*p.max);
    if (!p.choices.empty()) {
        out += "one of ";
        for (std::size_t i = 0; i < p.choices.size(); ++i) out += (i ? ", " : "") + format_value(p.choices[i]);
    }
    return out;
}

void print_table(std::ostream& out, const std::vector<ScriptParameter>& parameters) {
    std::size_t name_width = 0, value_width = 0, limits_width = 0;
    for (const ScriptParameter& p : parameters) {
        name_width = std::max(name_width, p.name.size());
        value_width = std::max(value_width, format_value(p.value).size());
        limits_width = std::max(limits_width, limits_text(p).size());
    }
    for (const ScriptParameter& p : parameters) {
        std::string line = fmt::format("{:<{}}  {:<{}}  {:<{}}  {}", p.name, name_width, format_value(p.value),
                                       value_width, limits_text(p), limits_width, p.description);
        while (!line.empty() && line.back() == ' ') line.pop_back();
        out << line << '\n';
    }
}

}  // namespace

void add_params_command(CLI::App& app, CommandAction& action) {
    struct ParamsOptions {
        std::string file;
        ScriptInputs inputs;
        bool json = false;
    };
    auto options = std::make_shared<ParamsOptions>();
    CLI::App* params = app.add_subcommand("params", "List a script's parameters, their values and ranges");
    add_limit_options(*params);
    params->add_option("FILE", options->file, "The script (- reads standard input)")->required();
    params->add_flag("--json", options->json, "Print JSON, for tools and the viewer");
    add_script_input_options(*params, options->inputs);
    params->callback([&action, options] {
        action = [options] {
            // The script runs, so that defaults computed from other bindings have their
            // values; what it prints is not shown.
            NullBuffer discard;
            std::ostream quiet(&discard);
            LoadedScript loaded = load_script(options->file, ErrorMode::StopAtFirst, options->inputs, &quiet);
            if (loaded.exit_code != kExitOk) return loaded.exit_code;
            const std::vector<ScriptParameter>& parameters = loaded.interpreter->parameters();
            if (options->json)
                std::cout << parameters_json(parameters, loaded.interpreter->sources()).dump(2) << '\n';
            else if (parameters.empty())
                std::cout << "(no parameters)\n";
            else
                print_table(std::cout, parameters);
            return check_standard_output(kExitOk);
        };
    });
}

}  // namespace imp::cli
