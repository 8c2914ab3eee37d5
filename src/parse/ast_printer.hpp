#pragma once
// Prints the AST as S-expressions, one statement per line, which makes precedence
// visible: `a | b & c - d` prints as (| a (& b (- c d))).

#include <string>

#include "parse/ast.hpp"

namespace imp {

std::string print_ast(const Expr& expr);
std::string print_ast(const Stmt& stmt);
std::string print_ast(const Program& program);   // one line per statement

}  // namespace imp
