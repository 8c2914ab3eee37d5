// print and assert: a script's way to talk to the person running it.

#include <ostream>

#include <fmt/format.h>

#include "eval/builtins.hpp"
#include "eval/error.hpp"

namespace imp {

void register_output_builtins(BuiltinRegistry& r) {
    r.add({"print(values...)", "output",
           "Prints its arguments on one line, separated by spaces, and returns nil. Strings print "
           "without quotes; shapes print as a one-line summary.",
           "print(\"radius\", 2 * 3)   # radius 6", [](const Arguments& args, CallContext& ctx) -> Value {
               std::string line;
               for (std::size_t k = 0; k < args.rest().size(); ++k) {
                   if (k) line += ' ';
                   line += display_value(args.rest()[k]);
               }
               ctx.out() << line << '\n';
               return Value();
           }});
    r.add({"assert(condition, message = \"assertion failed\")", "output",
           "Stops the script with an error (showing message) unless condition is true. Returns nil. The "
           "message is usually a string, often made with format; any other value shows as str writes it.",
           "assert(len(v) == 3, format(\"v must be a point, got {}\", v))",
           [](const Arguments& args, CallContext& ctx) -> Value {
               if (!args.boolean(0))
                   ctx.error(args.has(1) ? fmt::format("assertion failed: {}", display_value(args.get(1)))
                                         : std::string("assertion failed"));
               return Value();
           }});
}

}  // namespace imp
