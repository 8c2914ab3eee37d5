#include "eval/session.hpp"

#include "parse/ast_printer.hpp"
#include "parse/parser.hpp"
#include "source/utf8.hpp"

namespace imp {

Session::Session(Interpreter& interpreter, std::string name)
    : interpreter_(interpreter), name_(std::move(name)), module_(interpreter.new_module(name_)) {
    interpreter_.allow_rebinding(module_);
}

Session::Outcome Session::submit(std::string text) {
    Outcome outcome;
    {
        // Incomplete input is detected before running anything.
        SourceFile probe(name_, text);
        if (!find_text_problem(text)) {
            ParseResult parsed = parse_program(probe, kNoFile);
            if (!parsed.ok() && parsed.incomplete) {
                outcome.incomplete = true;
                return outcome;
            }
        }
    }
    return outcome_of(interpreter_.run_in_module(module_, name_, std::move(text), true));
}

Session::Outcome Session::import_file(const std::string& path) { return outcome_of(interpreter_.import_into(module_, path)); }

Session::Outcome Session::outcome_of(RunResult result) {
    Outcome outcome;
    outcome.errors = std::move(result.errors);
    outcome.warnings = std::move(result.warnings);
    outcome.value = std::move(result.value);
    return outcome;
}

std::string Session::ast(std::string text, std::vector<Diagnostic>& errors) {
    ParseResult parsed = interpreter_.parse(name_, std::move(text));
    if (!parsed.ok()) {
        errors = std::move(parsed.errors);
        return {};
    }
    return print_ast(*parsed.program);
}

}  // namespace imp
