// Strings from values: str, format and join. Numbers are written in shortest
// round-trip form unless a format spec says otherwise.

#include <fmt/format.h>

#include "base/memory_budget.hpp"
#include "eval/builtins.hpp"
#include "eval/error.hpp"
#include "eval/format_text.hpp"

namespace imp {

void register_string_builtins(BuiltinRegistry& r) {
    r.add({"str(v)", "strings",
           "The text of any value, as print writes it: numbers in the shortest form that reads back exactly, "
           "strings as they are, vectors in brackets, shapes as their summary.",
           "str(0.1 + 0.2)   # \"0.30000000000000004\"", [](const Arguments& args, CallContext&) -> Value {
               return Value::string(display_value(args.get(0)));
           }});
    r.add({"format(pattern, values...)", "strings",
           "The pattern with each placeholder replaced by a value: {} the next value as str writes it, {1} "
           "value 1 (from 0), {:.3f} a number with 3 decimals; the spec after `:` is "
           "[[fill]align][sign][0][width][.precision][type] with the types f, e, g and %. A spec for numbers "
           "applies to each number of a vector. {{ and }} are braces.",
           "format(\"{} holes, {:.2f} mm\", 6, 2.5)   # \"6 holes, 2.50 mm\"",
           [](const Arguments& args, CallContext&) -> Value {
               const std::string& pattern = args.string(0);
               auto text = format_text(pattern, args.rest());
               if (auto* problem = std::get_if<FormatProblem>(&text)) {
                   Span at = problem->value ? args.rest_span(*problem->value) : args.span(0);
                   throw ScriptError(at, "`format`: " + problem->message);
               }
               return Value::string(std::move(std::get<std::string>(text)));
           }});
    r.add({"join(items, separator = \"\")", "strings",
           "The items' texts (as str writes them) one after another, with the separator between them.",
           "join([1, 2, 3], \", \")   # \"1, 2, 3\"", [](const Arguments& args, CallContext&) -> Value {
               const auto& items = args.vector(0);
               const std::string separator = args.string_or(1, "");
               std::string out;
               for (std::size_t i = 0; i < items.size(); ++i) {
                   std::string text = display_value(items[i]);
                   check_memory_room(out.size() + separator.size() + text.size());
                   if (i) out += separator;
                   out += text;
               }
               return Value::string(std::move(out));
           }});
}

}  // namespace imp
