// List builtins: range makes vectors of numbers; map, filter and sum go over the
// items of any vector. Comprehensions ([f(i) for i in xs if c]) are syntax, in the
// interpreter.

#include <cmath>

#include <fmt/format.h>

#include "base/balanced_reduce.hpp"
#include "eval/builtins.hpp"
#include "eval/error.hpp"
#include "eval/list_builder.hpp"
#include "eval/operators.hpp"

namespace imp {

namespace {

double finite_number(const Arguments& args, std::size_t i) {
    const double v = args.number(i);
    if (!std::isfinite(v))
        args.fail(i, fmt::format("`range` needs finite numbers, got {} for `{}`", format_number(v),
                                 args.builtin().params[i].name));
    return v;
}

Value range_of(const Arguments& args) {
    double start = 0, stop = 0;
    if (args.has(1)) {
        start = finite_number(args, 0);
        stop = finite_number(args, 1);
    } else {
        stop = finite_number(args, 0);
    }
    const double step = args.has(2) ? finite_number(args, 2) : 1.0;
    if (step == 0) args.fail(2, "`range` needs a step other than 0");
    // Items are start + i * step (not a running sum, which would gather rounding),
    // for as long as they stay short of stop.
    double count = std::max(0.0, std::ceil((stop - start) / step));
    // So many items are far past the memory budget: asking for them gives its error.
    constexpr double kMostCounted = 9007199254740992.0;   // 2^53, where doubles stop counting by one
    if (count >= kMostCounted) ListBuilder too_many(static_cast<std::size_t>(kMostCounted));
    while (count > 0 && (step > 0 ? start + (count - 1) * step >= stop : start + (count - 1) * step <= stop)) --count;
    ListBuilder items(static_cast<std::size_t>(count));
    for (std::size_t i = 0; static_cast<double>(i) < count; ++i)
        items.push(Value::number(start + static_cast<double>(i) * step));
    return items.finish();
}

// map and filter take the function and the vector in either order, so that
// `xs.map(f)` reads as well as `map(f, xs)`.
struct FunctionAndItems {
    const Value& function;
    const std::vector<Value>& items;
};

FunctionAndItems function_and_items(const Arguments& args) {
    if (args.get(0).is_vector() && args.get(1).is_function()) return {args.get(1), args.get(0).as_vector()};
    return {args.function(0), args.vector(1)};
}

Value sum_of(const Arguments& args, CallContext& ctx) {
    const auto& items = args.vector(0);
    if (items.empty()) return Value::number(0);
    const bool vectors = items[0].is_vector();
    for (std::size_t i = 0; i < items.size(); ++i) {
        const Value& v = items[i];
        if (vectors ? v.is_vector() : is_scalar(v)) continue;
        std::string hint = v.is_shape() ? "; for the union of shapes write union(xs)" : "";
        std::string first = i > 0 ? fmt::format(" and item 0 {}", with_article(items[0].type_name())) : "";
        args.fail(0, fmt::format("`sum` adds numbers, fields or vectors, all of one kind, but item {} is {}{}{}", i,
                                 with_article(v.type_name()), first, hint));
    }
    return reduce_balanced(std::span<const Value>(items), [&](const Value& a, const Value& b) {
        return apply_binary(BinaryOp::Add, a, b, ctx.span());
    });
}

}  // namespace

void register_list_builtins(BuiltinRegistry& r) {
    r.add({"range(a, b = none, step = 1)", "lists",
           "range(n) is the vector [0, 1, ..., n - 1]; range(a, b) counts from a up to b, b itself left out; "
           "range(a, b, step) goes by step (a negative step counts down, to above b). Empty when it would "
           "count past b at once.",
           "range(0, 1, 0.25)   # [0, 0.25, 0.5, 0.75]", [](const Arguments& args, CallContext&) -> Value {
               return range_of(args);
           }});
    r.add({"map(f, xs)", "lists",
           "The vector of f(item) for each item of xs, in order. The arguments may come in either order, so "
           "xs.map(f) works too.",
           "map(sqrt, [1, 4, 9])   # [1, 2, 3]", [](const Arguments& args, CallContext& ctx) -> Value {
               auto [function, items] = function_and_items(args);
               ListBuilder out(items.size());
               for (const Value& item : items) out.push(ctx.call(function, {item}));
               return out.finish();
           }});
    r.add({"filter(f, xs)", "lists",
           "The items of xs for which f(item) is true, in order; f must return a bool. The arguments may come "
           "in either order.",
           "filter(is_even, range(6))   # [0, 2, 4], given fn is_even(n) = n % 2 == 0",
           [](const Arguments& args, CallContext& ctx) -> Value {
               auto [function, items] = function_and_items(args);
               ListBuilder out;
               for (std::size_t i = 0; i < items.size(); ++i) {
                   Value keep = ctx.call(function, {items[i]});
                   if (!keep.is_bool())
                       ctx.error(fmt::format("`filter` needs a function that returns a bool, but it returned {} "
                                             "for item {}",
                                             with_article(keep.type_name()), i));
                   if (keep.as_bool()) out.push(items[i]);
               }
               return out.finish();
           }});
    r.add({"sum(xs)", "lists",
           "The sum of a vector of numbers, of fields, or of vectors (added item by item, so the sum of points "
           "is a point). The sum of an empty vector is 0.",
           "sum([1, 2, 3.5])   # 6.5", sum_of});
}

}  // namespace imp
