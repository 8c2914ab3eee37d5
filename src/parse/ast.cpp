#include "parse/ast.hpp"

#include <type_traits>

namespace imp {

std::string_view unary_op_symbol(UnaryOp op) {
    return op == UnaryOp::Negate ? "-" : "!";
}

std::string_view binary_op_symbol(BinaryOp op) {
    switch (op) {
    case BinaryOp::Add: return "+";
    case BinaryOp::Subtract: return "-";
    case BinaryOp::Multiply: return "*";
    case BinaryOp::Divide: return "/";
    case BinaryOp::Modulo: return "%";
    case BinaryOp::Concat: return "++";
    case BinaryOp::Intersect: return "&";
    case BinaryOp::Union: return "|";
    case BinaryOp::Equal: return "==";
    case BinaryOp::NotEqual: return "!=";
    case BinaryOp::Less: return "<";
    case BinaryOp::LessEqual: return "<=";
    case BinaryOp::Greater: return ">";
    case BinaryOp::GreaterEqual: return ">=";
    case BinaryOp::And: return "&&";
    case BinaryOp::Or: return "||";
    }
    return "?";
}

std::optional<Binder> binder_of(const Stmt& stmt) {
    return std::visit(
        [](const auto& s) -> std::optional<Binder> {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, LetStmt> || std::is_same_v<T, FnStmt> || std::is_same_v<T, ParamStmt>)
                return Binder{s.name, s.name_span};
            else
                return std::nullopt;
        },
        stmt.node);
}

}  // namespace imp
