#pragma once
// Errors raised while evaluating a script. A ScriptError carries a finished
// Diagnostic (span, message, notes); the interpreter adds call-stack notes as it
// unwinds and hands it to whoever ran the script.

#include <exception>
#include <string>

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
    // Calls not listed as notes, to keep long recursions brief.
    std::size_t omitted_frames = 0;
    std::size_t listed_frames = 0;
};

}  // namespace imp
