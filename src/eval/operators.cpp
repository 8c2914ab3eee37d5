#include "eval/operators.hpp"

#include <fmt/format.h>

#include "eval/error.hpp"
#include "eval/list_builder.hpp"
#include "eval/shape_args.hpp"
#include "base/memory_budget.hpp"
#include "field/csg.hpp"

namespace imp {

namespace {

Op arithmetic_op(BinaryOp op) {
    switch (op) {
    case BinaryOp::Add: return Op::Add;
    case BinaryOp::Subtract: return Op::Sub;
    case BinaryOp::Multiply: return Op::Mul;
    case BinaryOp::Divide: return Op::Div;
    default: return Op::Mod;
    }
}

[[noreturn]] void fail(Span span, std::string message) { throw ScriptError(span, std::move(message)); }

// Two shapes or two profiles: operands that `|` and `&` would combine.
bool same_regions(const Value& a, const Value& b) {
    return (a.is_shape() && b.is_shape()) || (a.is_profile() && b.is_profile());
}

std::string got(const Value& a, const Value& b) {
    return fmt::format("got {} and {}", a.type_name(), b.type_name());
}

// The graph shared by the operands (at least one is a field).
const std::shared_ptr<Graph>& graph_of(const Value& a, const Value& b) {
    return a.is_field() ? a.as_field().graph : b.as_field().graph;
}

NodeId node_in(Graph& g, const Value& v) {
    return v.is_field() ? v.as_field().node : g.constant(v.as_number());
}

Value scalar_op(Op op, const Value& a, const Value& b) {
    if (a.is_number() && b.is_number()) return Value::number(apply_op(op, a.as_number(), b.as_number()));
    const auto& graph = graph_of(a, b);
    NodeId node = graph->binary(op, node_in(*graph, a), node_in(*graph, b));
    return Value::field({graph, node});
}

// Vector element-wise with a vector (same length) or with a scalar on either side.
Value vector_op(BinaryOp op, const Value& a, const Value& b, Span span) {
    std::vector<Value> out;
    if (a.is_vector() && b.is_vector()) {
        const auto& x = a.as_vector();
        const auto& y = b.as_vector();
        if (x.size() != y.size())
            fail(span, fmt::format("`{}` needs vectors of the same length, got {} and {}{}",
                                   binary_op_symbol(op), x.size(), y.size(),
                                   op == BinaryOp::Add ? " (it adds item by item; to join two vectors write `a ++ b`)"
                                                       : ""));
        out.reserve(x.size());
        for (std::size_t i = 0; i < x.size(); ++i) out.push_back(apply_binary(op, x[i], y[i], span));
    } else if (a.is_vector()) {
        for (const Value& v : a.as_vector()) out.push_back(apply_binary(op, v, b, span));
    } else {
        for (const Value& v : b.as_vector()) out.push_back(apply_binary(op, a, v, span));
    }
    return Value::vector(std::move(out));
}

Value arithmetic(BinaryOp op, const Value& a, const Value& b, Span span) {
    std::string_view sym = binary_op_symbol(op);
    if (is_scalar(a) && is_scalar(b)) return scalar_op(arithmetic_op(op), a, b);
    switch (op) {
    case BinaryOp::Add:
    case BinaryOp::Subtract:
        if (a.is_vector() && b.is_vector()) return vector_op(op, a, b, span);
        if (op == BinaryOp::Add && a.is_string() && b.is_string()) {
            check_memory_room(a.as_string().size() + b.as_string().size());
            return Value::string(a.as_string() + b.as_string());
        }
        if (op == BinaryOp::Subtract && (a.is_shape() || b.is_shape()))
            fail(span, fmt::format("`-` needs two shapes, {}", got(a, b)));
        if (op == BinaryOp::Subtract && (a.is_profile() || b.is_profile()))
            fail(span, fmt::format("`-` needs two profiles, {}", got(a, b)));
        if ((a.is_vector() && is_scalar(b)) || (is_scalar(a) && b.is_vector()))
            fail(span, fmt::format("`{}` cannot combine a vector with a {}; both sides must be "
                                   "vectors of the same length",
                                   sym, a.is_vector() ? b.type_name() : a.type_name()));
        fail(span, fmt::format("`{}` needs two numbers, fields or vectors{}, {}{}", sym,
                               op == BinaryOp::Add ? " (or two strings)" : "", got(a, b),
                               same_regions(a, b) ? shape_operator_hint(op) : ""));
    case BinaryOp::Multiply:
        if ((a.is_vector() && is_scalar(b)) || (is_scalar(a) && b.is_vector())) return vector_op(op, a, b, span);
        if (a.is_vector() && b.is_vector())
            fail(span, "`*` cannot multiply two vectors; use dot(a, b) or cross(a, b)");
        fail(span, fmt::format("`*` needs numbers or fields, or a vector and a number, {}{}", got(a, b),
                               same_regions(a, b) ? shape_operator_hint(op) : ""));
    case BinaryOp::Divide:
        if (a.is_vector() && is_scalar(b)) return vector_op(op, a, b, span);
        fail(span, fmt::format("`/` needs numbers or fields, or a vector divided by a number, {}", got(a, b)));
    default:
        fail(span, fmt::format("`%` needs two numbers or fields, {}", got(a, b)));
    }
}

// `++` joins two vectors (any items) or two strings.
Value concatenate(const Value& a, const Value& b, Span span) {
    if (a.is_vector() && b.is_vector()) {
        ListBuilder out(a.as_vector().size() + b.as_vector().size());
        out.append(a.as_vector());
        out.append(b.as_vector());
        return out.finish();
    }
    if (a.is_string() && b.is_string()) {
        check_memory_room(a.as_string().size() + b.as_string().size());
        return Value::string(a.as_string() + b.as_string());
    }
    std::string hint = a.is_vector() || b.is_vector()
                           ? fmt::format("; to add one item write `{}`", a.is_vector() ? "xs ++ [item]" : "[item] ++ xs")
                           : "";
    fail(span, fmt::format("`++` joins two vectors or two strings, {}{}", got(a, b), hint));
}

// 2D CSG: profiles combine with profiles only.
Value profile_csg(BinaryOp op, const Value& a, const Value& b, Span span) {
    if (!a.is_profile() || !b.is_profile()) {
        if (a.is_shape() || b.is_shape())
            fail(span, fmt::format("`{}` cannot combine a shape with a profile; {}", binary_op_symbol(op),
                                   kProfileIsNotASolid));
        fail(span, fmt::format("`{}` needs two profiles, {}", binary_op_symbol(op), got(a, b)));
    }
    const Shape& x = a.as_profile().region;
    const Shape& y = b.as_profile().region;
    if (x.graph != y.graph)
        fail(span, fmt::format("`{}` cannot combine profiles made by different interpreters", binary_op_symbol(op)));
    const Shape out = op == BinaryOp::Union ? shape_union(x, y)
                      : op == BinaryOp::Intersect ? shape_intersection(x, y)
                                                  : shape_difference(x, y);
    return Value::profile({out});
}

Value csg(BinaryOp op, const Value& a, const Value& b, Span span) {
    if (a.is_profile() || b.is_profile()) return profile_csg(op, a, b, span);
    if (!a.is_shape() || !b.is_shape())
        fail(span, fmt::format("`{}` needs two shapes, {}", binary_op_symbol(op), got(a, b)));
    const Shape& x = a.as_shape();
    const Shape& y = b.as_shape();
    if (x.graph != y.graph)
        fail(span, fmt::format("`{}` cannot combine shapes made by different interpreters",
                               binary_op_symbol(op)));
    if (op == BinaryOp::Union) return Value::shape(shape_union(x, y));
    if (op == BinaryOp::Intersect) return Value::shape(shape_intersection(x, y));
    return Value::shape(shape_difference(x, y));
}

Value compare(BinaryOp op, const Value& a, const Value& b, Span span) {
    if (!a.is_number() || !b.is_number()) {
        std::string hint = a.is_field() || b.is_field()
                               ? "; fields have no value until evaluated at a point"
                               : "";
        fail(span, fmt::format("`{}` needs two numbers, {}{}", binary_op_symbol(op), got(a, b), hint));
    }
    double x = a.as_number(), y = b.as_number();
    switch (op) {
    case BinaryOp::Less: return Value::boolean(x < y);
    case BinaryOp::LessEqual: return Value::boolean(x <= y);
    case BinaryOp::Greater: return Value::boolean(x > y);
    default: return Value::boolean(x >= y);
    }
}

}  // namespace

std::string_view shape_operator_hint(BinaryOp op) {
    switch (op) {
    case BinaryOp::Add: case BinaryOp::Or: return "; for the union of two shapes write `a | b`";
    case BinaryOp::Multiply: case BinaryOp::And: return "; for the intersection of two shapes write `a & b`";
    default: return "";
    }
}

Value apply_unary(UnaryOp op, const Value& v, Span span) {
    if (op == UnaryOp::Not) {
        if (!v.is_bool()) fail(span, fmt::format("`!` needs a bool, got {}", v.type_name()));
        return Value::boolean(!v.as_bool());
    }
    if (v.is_number()) return Value::number(-v.as_number());
    if (v.is_field()) return Value::field({v.as_field().graph, v.as_field().graph->neg(v.as_field().node)});
    if (v.is_shape()) return Value::shape(shape_complement(v.as_shape()));
    if (v.is_profile()) return Value::profile({shape_complement(v.as_profile().region)});
    if (v.is_vector()) {
        std::vector<Value> out;
        for (const Value& item : v.as_vector()) out.push_back(apply_unary(op, item, span));
        return Value::vector(std::move(out));
    }
    fail(span, fmt::format("`-` needs a number, field, vector or shape, got {}", v.type_name()));
}

Value apply_binary(BinaryOp op, const Value& a, const Value& b, Span span) {
    switch (op) {
    case BinaryOp::Add: case BinaryOp::Multiply: case BinaryOp::Divide: case BinaryOp::Modulo:
        return arithmetic(op, a, b, span);
    case BinaryOp::Subtract:
        if ((a.is_shape() || a.is_profile()) && (b.is_shape() || b.is_profile())) return csg(op, a, b, span);
        return arithmetic(op, a, b, span);
    case BinaryOp::Concat:
        return concatenate(a, b, span);
    case BinaryOp::Union: case BinaryOp::Intersect:
        return csg(op, a, b, span);
    case BinaryOp::Equal: return Value::boolean(values_equal(a, b));
    case BinaryOp::NotEqual: return Value::boolean(!values_equal(a, b));
    case BinaryOp::Less: case BinaryOp::LessEqual: case BinaryOp::Greater: case BinaryOp::GreaterEqual:
        return compare(op, a, b, span);
    case BinaryOp::And: case BinaryOp::Or:
        if (!a.is_bool() || !b.is_bool())
            fail(span, fmt::format("`{}` needs two bools, {}{}", binary_op_symbol(op), got(a, b),
                                   a.is_shape() ? shape_operator_hint(op) : ""));
        return Value::boolean(op == BinaryOp::And ? a.as_bool() && b.as_bool() : a.as_bool() || b.as_bool());
    }
    fail(span, "unknown operator");
}

std::optional<Value> apply_math(Op op, const Value& v) {
    if (v.is_number()) return Value::number(apply_op(op, v.as_number(), 0.0));
    if (v.is_field()) return Value::field({v.as_field().graph, v.as_field().graph->unary(op, v.as_field().node)});
    if (v.is_vector()) {
        std::vector<Value> out;
        for (const Value& item : v.as_vector()) {
            auto r = apply_math(op, item);
            if (!r) return std::nullopt;
            out.push_back(std::move(*r));
        }
        return Value::vector(std::move(out));
    }
    return std::nullopt;
}

std::optional<Value> apply_math(Op op, const Value& a, const Value& b) {
    if (!is_scalar(a) || !is_scalar(b)) return std::nullopt;
    return scalar_op(op, a, b);
}

}  // namespace imp
