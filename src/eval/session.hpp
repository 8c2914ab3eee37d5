#pragma once
// A persistent session for the REPL: statements arrive one input at a time and
// accumulate in one scope. An input that fails leaves the session exactly as it
// was (its bindings are removed again), so a typo never costs earlier work.

#include <string>
#include <vector>

#include "eval/interpreter.hpp"

namespace imp {

class Session {
public:
    explicit Session(Interpreter& interpreter, std::string name = "<repl>");

    struct Outcome {
        std::vector<Diagnostic> errors;
        std::vector<Diagnostic> warnings;
        std::optional<Value> value;   // the value of the input's last expression statement
        // The input stopped in the middle of a statement (an open bracket, a
        // trailing operator): read another line and submit both together.
        bool incomplete = false;
        bool ok() const { return errors.empty(); }
    };

    // Parses and runs one input (one or more statements).
    Outcome submit(std::string text);
    // Imports a script into the session (:load): everything it binds is bound here.
    Outcome import_file(const std::string& path);
    // The input's syntax tree as S-expressions, one statement per line (for :ast);
    // syntax errors are returned in `errors` instead.
    std::string ast(std::string text, std::vector<Diagnostic>& errors);

    ModuleId module() const { return module_; }
    Interpreter& interpreter() const { return interpreter_; }

private:
    static Outcome outcome_of(RunResult result);

    Interpreter& interpreter_;
    std::string name_;
    ModuleId module_;
};

}  // namespace imp
