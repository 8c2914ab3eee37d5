#pragma once
// The abstract syntax tree. Each node is a small struct; Expr and Stmt hold one of
// them in a variant together with the span of source text they came from.
//
// Method-call sugar is resolved by the parser: `a.f(b)` is a Call of `f` with
// arguments (a, b), marked `method` only so that the printer can show it.

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "base/memory_budget.hpp"
#include "source/source.hpp"

namespace imp {

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

enum class UnaryOp { Negate, Not };

enum class BinaryOp {
    Add, Subtract, Multiply, Divide, Modulo,
    Concat,      // ++
    Intersect,   // &
    Union,       // |
    Equal, NotEqual, Less, LessEqual, Greater, GreaterEqual,
    And, Or,     // && ||, short-circuit
};

std::string_view unary_op_symbol(UnaryOp op);
std::string_view binary_op_symbol(BinaryOp op);

struct NumberLiteral { double value; };
struct StringLiteral { std::string value; };
struct BoolLiteral { bool value; };
struct NameRef { std::string name; };
struct VectorLiteral { std::vector<ExprPtr> items; };
// quadric[A, ..., J] or quadric[[row0], [row1], [row2], [row3]]: the items as written.
struct QuadricLiteral { std::vector<ExprPtr> items; };
struct UnaryExpr { UnaryOp op; Span op_span; ExprPtr operand; };
struct BinaryExpr { BinaryOp op; Span op_span; ExprPtr left; ExprPtr right; };
struct NamedArg { std::string name; Span name_span; ExprPtr value; };
struct CallExpr {
    ExprPtr callee;
    std::vector<ExprPtr> args;
    std::vector<NamedArg> named;
    bool method = false;
};
struct IndexExpr { ExprPtr target; ExprPtr index; };
struct IfExpr { ExprPtr condition; ExprPtr then_branch; ExprPtr else_branch; };
// `for NAME in SOURCE` or `if CONDITION`, one clause of a comprehension.
struct ComprehensionClause {
    ExprPtr expr;            // the source vector of a `for`, the condition of an `if`
    std::string name;        // the loop variable; empty for an `if`
    Span name_span;
    bool is_for() const { return !name.empty(); }
};
// [ITEM for NAME in SOURCE if CONDITION ...]: the clauses in order, the first a `for`.
// Each `for` runs the clauses after it once per item of its source.
struct Comprehension { ExprPtr item; std::vector<ComprehensionClause> clauses; };
// let NAME = VALUE, ... in BODY: each value sees the names bound before it.
struct LocalBinding { std::string name; Span name_span; ExprPtr value; };
struct LetExpr { std::vector<LocalBinding> bindings; ExprPtr body; };

struct Expr {
    Span span;
    std::variant<NumberLiteral, StringLiteral, BoolLiteral, NameRef, VectorLiteral, QuadricLiteral,
                 UnaryExpr, BinaryExpr, CallExpr, IndexExpr, IfExpr, Comprehension, LetExpr>
        node;
    // Levels of nesting below this node (a literal is 1); the parser bounds it, so
    // that every recursive walk over the tree has bounded depth.
    std::uint32_t height = 1;
};

struct Param {
    std::string name;
    Span span;
    ExprPtr default_value;   // null when the parameter is required
};

struct LetStmt { std::string name; Span name_span; ExprPtr value; };
struct FnStmt { std::string name; Span name_span; std::vector<Param> params; ExprPtr body; };
// param NAME = DEFAULT, min: A, max: B, choices: [...]   # description
// A script's input: bound to DEFAULT unless the command line sets it (-D NAME=VALUE).
struct ParamStmt {
    std::string name;
    Span name_span;
    ExprPtr value;
    std::vector<NamedArg> options;   // min, max and choices, as written
    std::string description;         // the comment that ends its line, without `#`
};
struct ImportStmt { std::string path; Span path_span; };
struct ExprStmt { ExprPtr expr; };

struct Stmt {
    Span span;
    std::variant<LetStmt, FnStmt, ParamStmt, ImportStmt, ExprStmt> node;
};

// The name a statement binds (a binding, a function or a parameter), if any.
struct Binder {
    std::string_view name;
    Span name_span;
};
std::optional<Binder> binder_of(const Stmt& stmt);

struct Program {
    FileId file = kNoFile;
    std::vector<Stmt> statements;
    MemoryCharge memory;   // the tree's nodes, counted against the memory budget
};

}  // namespace imp
