// Math builtins. Each accepts numbers and fields (and numbers mixed with fields):
// on numbers it computes, on fields it builds graph nodes, so `sqrt(x*x + y*y) - 1`
// is a field. The one-argument ones also work element-wise on vectors.

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "base/balanced_reduce.hpp"
#include "eval/builtins.hpp"
#include "eval/error.hpp"
#include "eval/operators.hpp"

namespace imp {

namespace {

// A builtin for a one-argument graph op.
BuiltinFn unary_math(Op op) {
    return [op](const Arguments& args, CallContext&) -> Value {
        auto r = apply_math(op, args.get(0));
        if (!r) args.type_error(0, "number, field or vector of numbers");
        return *r;
    };
}

// A builtin for a two-argument graph op.
BuiltinFn binary_math(Op op) {
    return [op](const Arguments& args, CallContext&) -> Value {
        if (!is_scalar(args.get(0))) args.type_error(0, "number or field");
        if (!is_scalar(args.get(1))) args.type_error(1, "number or field");
        return *apply_math(op, args.get(0), args.get(1));
    };
}

// min and max: two or more numbers/fields, or one vector of them.
BuiltinFn extremum(Op op) {
    return [op](const Arguments& args, CallContext& ctx) -> Value {
        auto [values, spans, from_vector] = args.rest_spread();
        if (from_vector) {
            if (values.empty())
                ctx.error(fmt::format("`{}` needs at least one value, and the vector is empty", ctx.builtin().name));
        } else if (values.size() < 2) {
            ctx.error(fmt::format("`{}` needs two or more values, or one vector of them", ctx.builtin().name));
        }
        for (std::size_t i = 0; i < values.size(); ++i)
            if (!is_scalar(values[i]))
                throw ScriptError(spans[i], fmt::format("`{}` expects numbers or fields, got {}{}",
                                                        ctx.builtin().name, values[i].type_name(),
                                                        from_vector ? fmt::format(" (item {} of the vector)", i) : ""));
        return reduce_balanced(std::span<const Value>(values),
                               [op](const Value& a, const Value& b) { return *apply_math(op, a, b); });
    };
}

}  // namespace

void register_math_builtins(BuiltinRegistry& r) {
    struct Unary {
        const char* signature;
        Op op;
        const char* doc;
        const char* example;
    };
    const Unary unary[] = {
        {"sqrt(v)", Op::Sqrt, "Square root. sqrt of a negative number is nan.", "sqrt(16)   # 4"},
        {"abs(v)", Op::Abs, "Absolute value.", "abs(-2.5)   # 2.5"},
        {"sin(v)", Op::Sin, "Sine of an angle in radians (shapes take degrees; plain math takes radians, "
                            "as in every language).", "sin(pi / 2)   # 1"},
        {"cos(v)", Op::Cos, "Cosine of an angle in radians.", "cos(0)   # 1"},
        {"tan(v)", Op::Tan, "Tangent of an angle in radians.", "tan(pi / 4)   # about 1"},
        {"asin(v)", Op::Asin, "Arcsine, in radians.", "asin(1)   # pi / 2"},
        {"acos(v)", Op::Acos, "Arccosine, in radians.", "acos(1)   # 0"},
        {"atan(v)", Op::Atan, "Arctangent, in radians.", "atan(1)   # pi / 4"},
        {"exp(v)", Op::Exp, "e raised to v.", "exp(0)   # 1"},
        {"log(v)", Op::Log, "Natural logarithm. log(0) is -inf.", "log(exp(2))   # 2"},
        {"floor(v)", Op::Floor, "The largest whole number not above v.", "floor(-1.5)   # -2"},
        {"ceil(v)", Op::Ceil, "The smallest whole number not below v.", "ceil(1.2)   # 2"},
        {"round(v)", Op::Round, "The nearest whole number; halves round away from zero.", "round(2.5)   # 3"},
    };
    for (const Unary& u : unary)
        r.add({u.signature, "math",
               std::string(u.doc) + " Works on numbers, on fields (building a field) and element-wise on vectors.",
               u.example, unary_math(u.op)});

    r.add({"atan2(y, x)", "math",
           "The angle of the point (x, y) from the +x axis, in radians, in (-pi, pi]. Numbers or fields.",
           "atan2(1, 1)   # pi / 4", binary_math(Op::Atan2)});
    r.add({"pow(base, exponent)", "math", "base raised to exponent. Numbers or fields.", "pow(2, 10)   # 1024",
           binary_math(Op::Pow)});
    r.add({"min(values...)", "math",
           "The smallest of two or more numbers or fields, or of one vector of them. On fields this is "
           "a pointwise minimum (a sharp union of the fields).",
           "min(3, 1, 2)   # 1", extremum(Op::Min)});
    r.add({"max(values...)", "math",
           "The largest of two or more numbers or fields, or of one vector of them.",
           "max([3, 1, 2])   # 3", extremum(Op::Max)});
    r.add({"clamp(v, lo, hi)", "math", "v limited to the range [lo, hi], that is max(lo, min(v, hi)). "
                                       "Numbers or fields.",
           "clamp(7, 0, 5)   # 5", [](const Arguments& args, CallContext&) -> Value {
               for (std::size_t i = 0; i < 3; ++i)
                   if (!is_scalar(args.get(i))) args.type_error(i, "number or field");
               if (args.get(1).is_number() && args.get(2).is_number() &&
                   args.get(1).as_number() > args.get(2).as_number())
                   args.fail(1, fmt::format("`clamp` needs lo <= hi, got lo = {} and hi = {}",
                                            format_number(args.get(1).as_number()),
                                            format_number(args.get(2).as_number())));
               return *apply_math(Op::Max, args.get(1), *apply_math(Op::Min, args.get(0), args.get(2)));
           }});
    r.add({"pi", "math", "The constant pi = 3.14159...", "2 * pi",
           [](const Arguments&, CallContext&) { return Value::number(std::numbers::pi); }});

    // The coordinate fields: shapes are built from these.
    r.add({"x", "fields", "The field whose value at a point is its x coordinate. Arithmetic and math "
                          "on fields build new fields: sqrt(x*x + y*y + z*z) - 1 is a unit sphere's field.",
           "x * x + y * y - 1", [](const Arguments&, CallContext& ctx) {
               return Value::field({ctx.graph_ptr(), ctx.graph().x()});
           }});
    r.add({"y", "fields", "The field of the y coordinate.", "y - 2",
           [](const Arguments&, CallContext& ctx) { return Value::field({ctx.graph_ptr(), ctx.graph().y()}); }});
    r.add({"z", "fields", "The field of the z coordinate.", "abs(z) - 1",
           [](const Arguments&, CallContext& ctx) { return Value::field({ctx.graph_ptr(), ctx.graph().z()}); }});
}

}  // namespace imp
