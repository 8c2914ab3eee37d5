#include "eval/builtin_registry.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "base/text.hpp"
#include "eval/error.hpp"
#include "eval/shape_args.hpp"

namespace imp {

namespace {

// Splits "a, b = [1, 2], c..." at the commas that are not inside brackets or quotes.
std::vector<std::string> split_parameters(std::string_view list) {
    std::vector<std::string> out;
    int depth = 0;
    bool in_string = false;
    std::size_t start = 0;
    for (std::size_t i = 0; i < list.size(); ++i) {
        char c = list[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
        } else if (c == '"') in_string = true;
        else if (c == '(' || c == '[') ++depth;
        else if (c == ')' || c == ']') --depth;
        else if (c == ',' && depth == 0) {
            out.emplace_back(trim(list.substr(start, i - start), kBlanks));
            start = i + 1;
        }
    }
    std::string last(trim(list.substr(start), kBlanks));
    if (!last.empty() || !out.empty()) out.push_back(last);
    return out;
}

void parse_signature(Builtin& b) {
    auto bad = [&](std::string_view why) {
        throw std::invalid_argument(fmt::format("builtin signature `{}`: {}", b.signature, why));
    };
    std::string_view sig = b.signature;
    std::size_t open = sig.find('(');
    if (open == std::string_view::npos) {
        b.name = trim(sig, kBlanks);
        b.is_constant = true;
        if (!is_name(b.name)) bad("not a name");
        return;
    }
    b.name = trim(sig.substr(0, open), kBlanks);
    if (!is_name(b.name)) bad("the function name is not a name");
    if (sig.back() != ')') bad("must end with `)`");
    for (const std::string& p : split_parameters(sig.substr(open + 1, sig.size() - open - 2))) {
        BuiltinParam param;
        std::string text = p;
        if (!b.params.empty() && b.params.back().variadic) bad("only the last parameter may be variadic");
        if (text.size() > 3 && text.ends_with("...")) {
            param.variadic = true;
            text = trim(text.substr(0, text.size() - 3), kBlanks);
        }
        std::size_t eq = text.find('=');
        if (eq != std::string::npos) {
            param.optional = true;
            text = trim(text.substr(0, eq), kBlanks);
        } else if (!param.variadic && !b.params.empty() && b.params.back().optional) {
            bad("a required parameter follows an optional one");
        }
        if (!is_name(text)) bad(fmt::format("`{}` is not a parameter name", p));
        param.name = text;
        b.params.push_back(std::move(param));
    }
}

}  // namespace

std::string with_article(std::string_view noun) {
    bool vowel = !noun.empty() && std::string_view("aeiou").find(noun[0]) != std::string_view::npos;
    return fmt::format("{} {}", vowel ? "an" : "a", noun);
}

std::size_t Builtin::required_count() const {
    return static_cast<std::size_t>(std::count_if(params.begin(), params.end(), [](const BuiltinParam& p) {
        return !p.optional && !p.variadic;
    }));
}

const Builtin& BuiltinRegistry::add(BuiltinSpec spec) {
    auto b = std::make_unique<Builtin>();
    b->signature = std::move(spec.signature);
    b->category = std::move(spec.category);
    b->doc = std::move(spec.doc);
    b->example = std::move(spec.example);
    b->fn = std::move(spec.fn);
    parse_signature(*b);
    if (!b->fn) throw std::invalid_argument(fmt::format("builtin `{}` has no implementation", b->name));
    if (by_name_.count(b->name)) throw std::invalid_argument(fmt::format("builtin `{}` added twice", b->name));
    by_name_.emplace(b->name, b.get());
    builtins_.push_back(std::move(b));
    return *builtins_.back();
}

const Builtin* BuiltinRegistry::find(std::string_view name) const {
    auto it = by_name_.find(std::string(name));
    return it == by_name_.end() ? nullptr : it->second;
}

std::vector<const Builtin*> BuiltinRegistry::list() const {
    std::vector<const Builtin*> out;
    for (const auto& b : builtins_) out.push_back(b.get());
    std::sort(out.begin(), out.end(), [](const Builtin* a, const Builtin* b) { return a->name < b->name; });
    return out;
}

std::vector<const Builtin*> BuiltinRegistry::list(std::string_view category) const {
    std::vector<const Builtin*> out;
    for (const Builtin* b : list())
        if (b->category == category) out.push_back(b);
    return out;
}

std::vector<std::string> BuiltinRegistry::categories() const {
    std::set<std::string> names;
    for (const auto& b : builtins_) names.insert(b->category);
    return {names.begin(), names.end()};
}

// ---- Arguments

Arguments::Arguments(const Builtin& builtin, Span call_span, std::vector<Slot> slots,
                     std::vector<Value> rest, std::vector<Span> rest_spans)
    : builtin_(builtin), call_span_(call_span), slots_(std::move(slots)), rest_(std::move(rest)),
      rest_spans_(std::move(rest_spans)) {}

Arguments::Spread Arguments::rest_spread() const {
    if (rest_.size() == 1 && rest_[0].is_vector()) {
        const std::vector<Value>& items = rest_[0].as_vector();
        return {items, std::vector<Span>(items.size(), rest_spans_[0]), true};
    }
    return {rest_, rest_spans_, false};
}

const Value& Arguments::get(std::size_t i) const {
    if (!has(i)) {
        std::string name = i < builtin_.params.size() ? builtin_.params[i].name : std::to_string(i);
        throw ScriptError(call_span_, fmt::format("`{}` needs an argument for `{}`", builtin_.name, name));
    }
    return *slots_[i].value;
}

void Arguments::type_error(std::size_t i, std::string_view expected) const {
    std::string name = i < builtin_.params.size() ? builtin_.params[i].name : std::to_string(i);
    throw ScriptError(span(i), fmt::format("`{}` expects {} for `{}`, got {}", builtin_.name,
                                           with_article(expected), name, get(i).type_name()));
}

void Arguments::rest_type_error(std::size_t k, std::string_view expected) const {
    throw ScriptError(rest_spans_[k], fmt::format("`{}` expects {} for argument {}, got {}", builtin_.name,
                                                  with_article(expected), k + 1 + slots_.size(),
                                                  rest_[k].type_name()));
}

void Arguments::fail(std::size_t i, std::string message) const {
    throw ScriptError(span(i), std::move(message));
}

double Arguments::number(std::size_t i) const {
    const Value& v = get(i);
    if (!v.is_number()) type_error(i, "number");
    return v.as_number();
}

double Arguments::number_or(std::size_t i, double fallback) const {
    return has(i) ? number(i) : fallback;
}

long long Arguments::integer(std::size_t i) const {
    double v = number(i);
    if (std::floor(v) != v || std::fabs(v) > 9.0e15)
        fail(i, fmt::format("`{}` expects a whole number for `{}`, got {}", builtin_.name,
                            builtin_.params[i].name, format_number(v)));
    return static_cast<long long>(v);
}

bool Arguments::boolean(std::size_t i) const {
    const Value& v = get(i);
    if (!v.is_bool()) type_error(i, "bool");
    return v.as_bool();
}

bool Arguments::boolean_or(std::size_t i, bool fallback) const {
    return has(i) ? boolean(i) : fallback;
}

const std::string& Arguments::string(std::size_t i) const {
    const Value& v = get(i);
    if (!v.is_string()) type_error(i, "string");
    return v.as_string();
}

std::string Arguments::string_or(std::size_t i, std::string fallback) const {
    return has(i) ? string(i) : fallback;
}

glm::dvec3 Arguments::vec3(std::size_t i) const {
    const Value& v = get(i);
    auto p = v.to_vec3();
    if (!p) {
        if (v.is_vector())
            fail(i, fmt::format("`{}` expects a vector of 3 numbers for `{}`, got a vector of {} {}",
                                builtin_.name, builtin_.params[i].name, v.as_vector().size(),
                                v.as_vector().size() == 1 ? "value" : "values"));
        type_error(i, "vector of 3 numbers");
    }
    return *p;
}

glm::dvec3 Arguments::vec3_or(std::size_t i, glm::dvec3 fallback) const {
    return has(i) ? vec3(i) : fallback;
}

const std::vector<Value>& Arguments::vector(std::size_t i) const {
    const Value& v = get(i);
    if (!v.is_vector()) type_error(i, "vector");
    return v.as_vector();
}

const Shape& Arguments::shape(std::size_t i) const {
    const Value& v = get(i);
    if (v.is_profile())
        fail(i, fmt::format("`{}` expects a shape for `{}`, got profile; {}", builtin_.name, builtin_.params[i].name,
                            kProfileIsNotASolid));
    if (!v.is_shape()) type_error(i, "shape");
    return v.as_shape();
}

const Field& Arguments::field(std::size_t i) const {
    const Value& v = get(i);
    if (!v.is_field()) type_error(i, "field");
    return v.as_field();
}

const Value& Arguments::function(std::size_t i) const {
    const Value& v = get(i);
    if (!v.is_function()) type_error(i, "function");
    return v;
}

}  // namespace imp
