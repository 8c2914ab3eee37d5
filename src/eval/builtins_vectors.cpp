// Vector builtins. dot, length and normalize accept vectors of numbers or fields
// (so length([x, y, z]) - 1 is a sphere's field); cross needs 3-vectors.

#include <cmath>

#include <fmt/format.h>

#include "eval/builtins.hpp"
#include "eval/error.hpp"
#include "eval/operators.hpp"
#include "source/utf8.hpp"

namespace imp {

namespace {

// The vector argument i, whose items must all be numbers or fields.
const std::vector<Value>& scalar_vector(const Arguments& args, std::size_t i) {
    const auto& items = args.vector(i);
    for (const Value& v : items)
        if (!is_scalar(v))
            args.fail(i, fmt::format("`{}` expects a vector of numbers or fields for `{}`, but it holds {}",
                                     args.builtin().name, args.builtin().params[i].name,
                                     with_article(v.type_name())));
    return items;
}

Value dot_of(const std::vector<Value>& a, const std::vector<Value>& b, Span span) {
    Value sum = Value::number(0.0);
    for (std::size_t i = 0; i < a.size(); ++i)
        sum = apply_binary(BinaryOp::Add, sum, apply_binary(BinaryOp::Multiply, a[i], b[i], span), span);
    return sum;
}

}  // namespace

void register_vector_builtins(BuiltinRegistry& r) {
    r.add({"dot(a, b)", "vectors", "The dot product of two vectors of the same length.",
           "dot([1, 2, 3], [4, 5, 6])   # 32", [](const Arguments& args, CallContext&) -> Value {
               const auto& a = scalar_vector(args, 0);
               const auto& b = scalar_vector(args, 1);
               if (a.size() != b.size())
                   args.fail(1, fmt::format("`dot` needs vectors of the same length, got {} and {}", a.size(),
                                            b.size()));
               return dot_of(a, b, args.call_span());
           }});
    r.add({"cross(a, b)", "vectors", "The cross product of two 3-vectors.", "cross([1, 0, 0], [0, 1, 0])   # [0, 0, 1]",
           [](const Arguments& args, CallContext&) -> Value {
               const auto& a = scalar_vector(args, 0);
               const auto& b = scalar_vector(args, 1);
               for (std::size_t i = 0; i < 2; ++i) {
                   std::size_t n = (i == 0 ? a : b).size();
                   if (n != 3) args.fail(i, fmt::format("`cross` needs 3-vectors, got a vector of length {}", n));
               }
               Span s = args.call_span();
               auto mul = [&](const Value& x, const Value& y) { return apply_binary(BinaryOp::Multiply, x, y, s); };
               auto sub = [&](const Value& x, const Value& y) { return apply_binary(BinaryOp::Subtract, x, y, s); };
               return Value::vector({sub(mul(a[1], b[2]), mul(a[2], b[1])), sub(mul(a[2], b[0]), mul(a[0], b[2])),
                                     sub(mul(a[0], b[1]), mul(a[1], b[0]))});
           }});
    r.add({"length(v)", "vectors", "The Euclidean length of a vector: sqrt(dot(v, v)).", "length([3, 4])   # 5",
           [](const Arguments& args, CallContext&) -> Value {
               const auto& v = scalar_vector(args, 0);
               return *apply_math(Op::Sqrt, dot_of(v, v, args.call_span()));
           }});
    r.add({"normalize(v)", "vectors", "The vector scaled to length 1. The zero vector cannot be normalized.",
           "normalize([3, 0, 4])   # [0.6, 0, 0.8]", [](const Arguments& args, CallContext&) -> Value {
               const auto& v = scalar_vector(args, 0);
               Value length = *apply_math(Op::Sqrt, dot_of(v, v, args.call_span()));
               if (length.is_number() && length.as_number() == 0.0)
                   args.fail(0, "`normalize` cannot normalize a vector of length 0");
               return apply_binary(BinaryOp::Divide, args.get(0), length, args.call_span());
           }});
    r.add({"len(v)", "vectors", "The number of items in a vector, or of characters in a string.",
           "len([1, 2, 3])   # 3", [](const Arguments& args, CallContext&) -> Value {
               const Value& v = args.get(0);
               if (v.is_string()) return Value::number(static_cast<double>(count_code_points(v.as_string())));
               return Value::number(static_cast<double>(args.vector(0).size()));
           }});
}

}  // namespace imp
