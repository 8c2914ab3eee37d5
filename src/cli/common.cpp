#include "cli/common.hpp"

#include "cli/commands.hpp"
#include "app/script_inputs.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <variant>

#include <unistd.h>

#include "parse/parser.hpp"
#include "source/read_file.hpp"
#include "source/suggest.hpp"
#include "source/utf8.hpp"

namespace imp::cli {

void print_usage_error(const std::string& message) {
    std::cout.flush();
    std::cerr << "imp: error: " << escape_control_characters(message) << '\n';
}

int check_standard_output(int status) {
    errno = 0;
    std::cout.flush();
    const bool flushed = std::fflush(stdout) == 0;
    const int error_number = errno;   // from whichever flush failed
    if (flushed && !std::ferror(stdout) && std::cout.good()) return status;
    std::cerr << "imp: error: cannot write standard output"
              << (error_number != 0 ? std::string(": ") + std::strerror(error_number) : std::string()) << '\n';
    return status == kExitOk ? kExitScriptError : status;
}

void exit_without_teardown(int status) {
    status = check_standard_output(status);
    std::cerr.flush();
    std::fflush(nullptr);
    std::_Exit(status);
}

namespace {
ColourMode colour_mode = ColourMode::automatic;
}  // namespace

void set_colour_mode(ColourMode mode) { colour_mode = mode; }

DiagnosticStyle diagnostic_style() {
    if (colour_mode != ColourMode::automatic) return {colour_mode == ColourMode::always};
    const char* no_colour = std::getenv("NO_COLOR");
    return {::isatty(STDERR_FILENO) == 1 && (no_colour == nullptr || *no_colour == '\0')};
}

void add_import_option(CLI::App& command, bool& allow_any_import) {
    command.add_flag("--allow-any-import", allow_any_import,
                     "Let imports read files outside the script's folder and $IMP_PATH (absolute paths, ..)");
}

void add_script_input_options(CLI::App& command, ScriptInputs& inputs) {
    add_import_option(command, inputs.allow_any_import);
    command
        .add_option("-D", inputs.settings,
                    "Set a parameter of the script (`param NAME = ...`), as an imp value: -D radius=3, "
                    "-D 'size=[1, 2, 3]', -D style=round (repeatable)")
        ->type_name("NAME=VALUE")
        ->allow_extra_args(false)
        ->check([](const std::string& text) {
            return parse_parameter_setting(text) ? std::string()
                                                 : "give NAME=VALUE, such as -D radius=3, not `" + text + "`";
        });
}

namespace {

// The settings, or the usage error when one names no parameter of the script or is
// given twice. The script's text is parsed for its `param` names; a script that does
// not parse is left for the run to report.
std::variant<std::vector<ParameterSetting>, std::string> check_settings(const std::vector<std::string>& given,
                                                                        const std::string& name,
                                                                        const std::string& text) {
    std::vector<ParameterSetting> settings;
    if (given.empty()) return settings;
    SourceFile file(name, text);
    ParseResult parsed = find_text_problem(text) ? ParseResult{} : parse_program(file, kNoFile);
    const bool known = parsed.program && parsed.ok();
    std::vector<std::string> declared = known ? declared_parameters(*parsed.program) : std::vector<std::string>{};
    for (const std::string& text_given : given) {
        ParameterSetting setting = *parse_parameter_setting(text_given);
        for (const ParameterSetting& earlier : settings)
            if (earlier.name == setting.name) return "-D " + setting.name + " is given twice";
        if (known && std::find(declared.begin(), declared.end(), setting.name) == declared.end()) {
            std::string message = "-D " + setting.name + ": `" + name + "` has no parameter `" + setting.name + "`";
            if (declared.empty()) return message + " (it declares none; write `param " + setting.name + " = ...`)";
            return message + did_you_mean(setting.name, declared);
        }
        settings.push_back(std::move(setting));
    }
    return settings;
}

}  // namespace

void print_errors(const Interpreter& interpreter, const std::vector<Diagnostic>& errors) {
    std::cout.flush();
    interpreter.render(std::cerr, errors, diagnostic_style());
}

LoadedScript load_script(const std::string& path, ErrorMode mode, const ScriptInputs& inputs, std::ostream* out,
                         std::string* errors) {
    LoadedScript loaded;
    InterpreterOptions options;
    options.out = out;
    options.imports = import_policy_from_environment(inputs.allow_any_import);
    // Keep-going runs (`imp check`) show each error as soon as it is found.
    const bool streaming = mode == ErrorMode::KeepGoing;
    auto streaming_to = std::make_shared<const Interpreter*>(nullptr);
    if (streaming)
        options.on_diagnostic = [streaming_to](const Diagnostic& d) {
            std::cout.flush();
            (*streaming_to)->render(std::cerr, d, diagnostic_style());
            std::cerr.flush();
        };
    auto usage_error = [&](const std::string& message) {
        print_usage_error(message);
        if (errors) *errors = "imp: error: " + message + "\n";
        loaded.interpreter = std::make_unique<Interpreter>(options);
        loaded.exit_code = kExitUsage;
        return std::move(loaded);
    };

    FileContents contents = read_source_file(path);
    if (!contents.text) return usage_error("cannot read `" + path + "`: " + contents.error);
    const std::string name = script_name(path);
    auto settings = check_settings(inputs.settings, name, *contents.text);
    if (auto* problem = std::get_if<std::string>(&settings)) return usage_error(*problem);
    options.parameter_settings = std::get<std::vector<ParameterSetting>>(std::move(settings));
    loaded.interpreter = std::make_unique<Interpreter>(options);
    *streaming_to = loaded.interpreter.get();
    loaded.result = loaded.interpreter->run_source(name, std::move(*contents.text), mode, script_folder(path));
    if (!streaming) {
        print_errors(*loaded.interpreter, loaded.result.warnings);
        print_errors(*loaded.interpreter, loaded.result.errors);
    }
    if (errors) {
        std::ostringstream text;
        loaded.interpreter->render(text, loaded.result.errors);
        *errors = text.str();
    }
    loaded.exit_code = loaded.result.ok() ? kExitOk : kExitScriptError;
    return loaded;
}

}  // namespace imp::cli
