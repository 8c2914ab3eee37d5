#include "parse/ast_printer.hpp"

#include <charconv>

#include "base/text.hpp"

namespace imp {

namespace {

std::string number_text(double v) {
    char buffer[64];
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, end);
}


class Printer {
public:
    void expr(const Expr& e) {
        std::visit([&](const auto& node) { print(node); }, e.node);
    }

    void stmt(const Stmt& s) {
        std::visit([&](const auto& node) { print(node); }, s.node);
    }

    std::string out;

private:
    void print(const NumberLiteral& n) { out += number_text(n.value); }
    void print(const StringLiteral& s) { out += quoted_literal(s.value); }
    void print(const BoolLiteral& b) { out += b.value ? "true" : "false"; }
    void print(const NameRef& n) { out += n.name; }

    void print(const VectorLiteral& v) {
        out += '[';
        list(v.items, "");
        out += ']';
    }

    void print(const QuadricLiteral& q) {
        out += "(quadric";
        list(q.items, " ");
        out += ')';
    }

    void print(const UnaryExpr& u) {
        out += '(';
        out += unary_op_symbol(u.op);
        out += ' ';
        expr(*u.operand);
        out += ')';
    }

    void print(const BinaryExpr& b) {
        out += '(';
        out += binary_op_symbol(b.op);
        out += ' ';
        expr(*b.left);
        out += ' ';
        expr(*b.right);
        out += ')';
    }

    void print(const CallExpr& c) {
        out += c.method ? "(method " : "(call ";
        expr(*c.callee);
        list(c.args, " ");
        for (const NamedArg& n : c.named) {
            out += ' ' + n.name + ": ";
            expr(*n.value);
        }
        out += ')';
    }

    void print(const IndexExpr& i) {
        out += "(index ";
        expr(*i.target);
        out += ' ';
        expr(*i.index);
        out += ')';
    }

    void print(const IfExpr& i) {
        out += "(if ";
        expr(*i.condition);
        out += ' ';
        expr(*i.then_branch);
        out += ' ';
        expr(*i.else_branch);
        out += ')';
    }

    void print(const Comprehension& c) {
        out += "(for ";
        expr(*c.item);
        for (const ComprehensionClause& clause : c.clauses) {
            out += clause.is_for() ? " (in " + clause.name + ' ' : std::string(" (if ");
            expr(*clause.expr);
            out += ')';
        }
        out += ')';
    }

    void print(const LetExpr& l) {
        out += "(let-in (";
        for (std::size_t i = 0; i < l.bindings.size(); ++i) {
            out += i ? " (" : "(";
            out += l.bindings[i].name + ' ';
            expr(*l.bindings[i].value);
            out += ')';
        }
        out += ") ";
        expr(*l.body);
        out += ')';
    }

    void print(const LetStmt& s) {
        out += "(let " + s.name + ' ';
        expr(*s.value);
        out += ')';
    }

    void print(const FnStmt& s) {
        out += "(fn " + s.name + " (";
        for (std::size_t i = 0; i < s.params.size(); ++i) {
            if (i) out += ' ';
            const Param& p = s.params[i];
            if (p.default_value) {
                out += '(' + p.name + ' ';
                expr(*p.default_value);
                out += ')';
            } else {
                out += p.name;
            }
        }
        out += ") ";
        expr(*s.body);
        out += ')';
    }

    void print(const ParamStmt& s) {
        out += "(param " + s.name + ' ';
        expr(*s.value);
        for (const NamedArg& option : s.options) {
            out += " (" + option.name + ' ';
            expr(*option.value);
            out += ')';
        }
        if (!s.description.empty()) out += ' ' + quoted_literal(s.description);
        out += ')';
    }

    void print(const ImportStmt& s) { out += "(import " + quoted_literal(s.path) + ')'; }
    void print(const ExprStmt& s) { expr(*s.expr); }

    // Items separated by spaces; `lead` goes before the first one.
    void list(const std::vector<ExprPtr>& items, const char* lead) {
        for (std::size_t i = 0; i < items.size(); ++i) {
            out += i ? " " : lead;
            expr(*items[i]);
        }
    }
};

}  // namespace

std::string print_ast(const Expr& expr) {
    Printer p;
    p.expr(expr);
    return p.out;
}

std::string print_ast(const Stmt& stmt) {
    Printer p;
    p.stmt(stmt);
    return p.out;
}

std::string print_ast(const Program& program) {
    std::string out;
    for (const Stmt& s : program.statements) out += print_ast(s) + '\n';
    return out;
}

}  // namespace imp
