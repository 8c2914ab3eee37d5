#pragma once
// Errors raised while evaluating a script. A ScriptError carries a finished
// Diagnostic (span, message, notes); the interpreter adds call-stack notes as it
// unwinds and hands it to whoever ran the script.

#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "source/diagnostic.hpp"

namespace imp {

class ScriptError : public std::exception {
public:
    ScriptError(Span span, std::string message)
        : diagnostic(Diagnostic::error(span, std::move(message))) {}
    explicit ScriptError(Diagnostic d) : diagnostic(std::move(d)) {}

    const char* what() const noexcept override { return diagnostic.message.c_str(); }

    Diagnostic diagnostic;
    // Set when the problem was already reported (an import that failed, a name whose
    // definition failed); the statement stops without a second message.
    bool already_reported = false;
    // The calls the error passed through, innermost first. Only a few inner ones
    // and the outermost are kept, so that a runaway recursion stays brief.
    std::vector<Diagnostic> inner_calls;
    std::optional<Diagnostic> outermost_call;
    std::size_t omitted_calls = 0;
};

}  // namespace imp
