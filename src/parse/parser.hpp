#pragma once
// The parser: a recursive-descent statement parser with a precedence-climbing
// expression parser. It recovers from errors at statement boundaries, so one run
// reports every syntax error (up to kMaxSyntaxErrors).
//
// Recursion is bounded: nesting deeper than kMaxNesting (brackets, unary operators,
// or the height of the resulting tree) is reported as an error, so input such as
// 200,000 open parentheses cannot overflow the stack.

#include <memory>
#include <vector>

#include "parse/ast.hpp"
#include "source/diagnostic.hpp"
#include "source/source.hpp"

namespace imp {

inline constexpr std::size_t kMaxSyntaxErrors = 20;
inline constexpr std::uint32_t kMaxNesting = 1000;

struct ParseResult {
    std::unique_ptr<Program> program;   // always set; holds every statement that parsed
    std::vector<Diagnostic> errors;
    // The first error is at the end of the input: more text could complete it (the
    // REPL uses this to ask for another line).
    bool incomplete = false;
    bool ok() const { return errors.empty(); }
};

ParseResult parse_program(const SourceFile& file, FileId id);

struct ExpressionParseResult {
    ExprPtr expr;   // null when there were errors
    MemoryCharge memory;   // the tree's nodes, counted against the memory budget
    std::vector<Diagnostic> errors;
    bool incomplete = false;
    bool ok() const { return errors.empty(); }
};

// Parses text that must hold exactly one expression (for `imp eval -e`).
ExpressionParseResult parse_expression(const SourceFile& file, FileId id);

}  // namespace imp
