#pragma once
// The builtin registry: every function (and constant) a script can use without
// defining it. Each builtin is described once, with everything the REPL's :help, the
// docs and error messages need:
//
//   registry.add({
//       .signature = "clamp(v, lo, hi)",
//       .category = "math",
//       .doc = "Limits v to the range [lo, hi]. Works on numbers and fields.",
//       .example = "clamp(7, 0, 5)   # 5",
//       .fn = [](const Arguments& args, CallContext& ctx) -> Value { ... },
//   });
//
// The signature is parsed: its parameter names are how named arguments are matched
// and how argument errors are worded ("`sphere` expects a number for `r`, got
// vector"); `name = default` marks an optional parameter (the implementation supplies
// the default, the text documents it) and `name...` a variadic last one. A signature
// without a parameter list ("pi") declares a constant: fn runs once per interpreter,
// with no arguments, and its result is bound to the name.
//
// Modules add their builtins in a register function called from default_builtins()
// (eval/builtins.hpp).

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "eval/value.hpp"
#include "source/source.hpp"

namespace imp {

class Interpreter;
class TapeMemo;
class Arguments;
class CallContext;

using BuiltinFn = std::function<Value(const Arguments& args, CallContext& ctx)>;

struct BuiltinSpec {
    std::string signature;   // "sphere(r, center = [0, 0, 0])", or "pi" for a constant
    std::string category;    // "math", "vectors", "output", "shapes", "queries", ...
    std::string doc;         // one paragraph: what it does, units, edge cases
    std::string example;     // one line of imp
    BuiltinFn fn;
};

struct BuiltinParam {
    std::string name;
    bool optional = false;
    bool variadic = false;
};

struct Builtin {
    std::string name;
    std::string signature;
    std::string category;
    std::string doc;
    std::string example;
    std::vector<BuiltinParam> params;   // a variadic parameter, if any, is last
    bool is_constant = false;
    BuiltinFn fn;

    std::size_t required_count() const;
    bool is_variadic() const { return !params.empty() && params.back().variadic; }
};

class BuiltinRegistry {
public:
    // Throws std::invalid_argument for a malformed signature or a name added twice:
    // both are mistakes in imp itself, found the first time it runs.
    const Builtin& add(BuiltinSpec spec);
    const Builtin* find(std::string_view name) const;
    std::vector<const Builtin*> list() const;   // sorted by name
    std::vector<const Builtin*> list(std::string_view category) const;
    std::vector<std::string> categories() const;   // sorted

private:
    std::vector<std::unique_ptr<Builtin>> builtins_;
    std::unordered_map<std::string, const Builtin*> by_name_;
};

// The arguments of one builtin call, matched to the builtin's parameters (positional
// first, then named). Index i refers to the i-th parameter of the signature; the
// variadic parameter's values are in rest(). The typed getters raise the standard
// errors, so implementations stay short:
//
//   double r = args.number(0);
//   glm::dvec3 c = args.vec3_or(1, glm::dvec3(0.0));
class Arguments {
public:
    struct Slot {
        std::optional<Value> value;
        Span span;   // where it was written; the call's span when absent
    };

    Arguments(const Builtin& builtin, Span call_span, std::vector<Slot> slots,
              std::vector<Value> rest, std::vector<Span> rest_spans);

    std::size_t size() const { return slots_.size(); }
    bool has(std::size_t i) const { return i < slots_.size() && slots_[i].value.has_value(); }
    const Value& get(std::size_t i) const;   // required parameters are always present
    Span span(std::size_t i) const { return i < slots_.size() ? slots_[i].span : call_span_; }
    Span call_span() const { return call_span_; }
    const Builtin& builtin() const { return builtin_; }

    double number(std::size_t i) const;
    double number_or(std::size_t i, double fallback) const;
    // A number that must be a whole number (counts, indices, resolutions).
    long long integer(std::size_t i) const;
    bool boolean(std::size_t i) const;
    bool boolean_or(std::size_t i, bool fallback) const;
    const std::string& string(std::size_t i) const;
    std::string string_or(std::size_t i, std::string fallback) const;
    glm::dvec3 vec3(std::size_t i) const;
    glm::dvec3 vec3_or(std::size_t i, glm::dvec3 fallback) const;
    const std::vector<Value>& vector(std::size_t i) const;
    const Shape& shape(std::size_t i) const;
    const Field& field(std::size_t i) const;
    const Value& function(std::size_t i) const;   // a value that can be called

    const std::vector<Value>& rest() const { return rest_; }
    Span rest_span(std::size_t k) const { return rest_spans_[k]; }

    // The variadic values spread out: the arguments themselves, or the items of a
    // lone vector argument (union(a, b, c) and union([a, b, c]) alike). Each item's
    // span is where it came from, for errors.
    struct Spread {
        std::vector<Value> values;
        std::vector<Span> spans;
        bool from_vector = false;   // the items of one vector argument
    };
    Spread rest_spread() const;

    // Errors at argument i: "`sphere` expects a number for `r`, got vector".
    [[noreturn]] void type_error(std::size_t i, std::string_view expected) const;
    [[noreturn]] void rest_type_error(std::size_t k, std::string_view expected) const;
    // Any other complaint about argument i: "`box` needs a positive size for `size`".
    [[noreturn]] void fail(std::size_t i, std::string message) const;

private:
    const Builtin& builtin_;
    Span call_span_;
    std::vector<Slot> slots_;
    std::vector<Value> rest_;
    std::vector<Span> rest_spans_;
};

// What a builtin may use besides its arguments.
class CallContext {
public:
    CallContext(Interpreter& interpreter, const Builtin& builtin, Span call_span)
        : interpreter_(interpreter), builtin_(builtin), span_(call_span) {}

    const Builtin& builtin() const { return builtin_; }
    Span span() const { return span_; }
    Interpreter& interpreter() const { return interpreter_; }
    // The expression graph shared by every field and shape of this interpreter.
    Graph& graph() const;
    const std::shared_ptr<Graph>& graph_ptr() const;
    // The interpreter's compiled tapes of the shapes that queries ask about.
    TapeMemo& tapes() const;
    // Where print() writes.
    std::ostream& out() const;
    // An error at the call.
    [[noreturn]] void error(std::string message) const;
    // Calls a function value (user or builtin) with positional arguments.
    Value call(const Value& function, std::vector<Value> args) const;

private:
    Interpreter& interpreter_;
    const Builtin& builtin_;
    Span span_;
};

// Article for a type name in messages: "a number", "an integer".
std::string with_article(std::string_view noun);

}  // namespace imp
