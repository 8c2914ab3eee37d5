#pragma once
// Parses text and prints it back as S-expressions, for compact expectations.

#include <string>

#include "parse/ast_printer.hpp"
#include "parse/parser.hpp"

namespace imp::testing {

inline std::string sexpr(const std::string& text) {
    SourceFile file("t.imp", text);
    ExpressionParseResult r = parse_expression(file, 0);
    if (!r.ok()) return "error: " + r.errors.front().message;
    return print_ast(*r.expr);
}

inline std::string program(const std::string& text) {
    SourceFile file("t.imp", text);
    ParseResult r = parse_program(file, 0);
    if (!r.ok()) return "error: " + r.errors.front().message;
    return print_ast(*r.program);
}

inline std::vector<std::string> errors(const std::string& text) {
    SourceFile file("t.imp", text);
    ParseResult r = parse_program(file, 0);
    std::vector<std::string> out;
    for (const Diagnostic& d : r.errors) {
        LineCol at = file.location(d.span.begin);
        out.push_back(std::to_string(at.line) + ":" + std::to_string(at.column) + ": " + d.message);
    }
    return out;
}

}  // namespace imp::testing
