#include "eval/parameters.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "base/text.hpp"
#include "scan/scanner.hpp"

namespace imp {

namespace {

bool is_plain_data(const Value& v) {
    if (v.is_number() || v.is_bool() || v.is_string()) return true;
    if (!v.is_vector()) return false;
    for (const Value& item : v.as_vector())
        if (!is_plain_data(item)) return false;
    return true;
}

// Whether `v` has the shape of `like`: the same type, and for vectors the same length
// and the same shape item by item.
bool same_shape(const Value& like, const Value& v) {
    if (like.type() != v.type()) return false;
    if (!like.is_vector()) return true;
    const auto& a = like.as_vector();
    const auto& b = v.as_vector();
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!same_shape(a[i], b[i])) return false;
    return true;
}

// "a number", "a vector of 3 numbers", "a vector of 2 items like [1, "a"]".
std::string describe_shape(const Value& v) {
    if (!v.is_vector()) return fmt::format("a {}", v.type_name());
    const auto& items = v.as_vector();
    const bool alike = !items.empty() && !items[0].is_vector() &&
                       std::all_of(items.begin(), items.end(), [&](const Value& i) { return i.type() == items[0].type(); });
    if (alike) return fmt::format("a vector of {} {}s", items.size(), items[0].type_name());
    return fmt::format("a vector of {} items like {}", items.size(), format_value(v));
}

std::string list_choices(const std::vector<Value>& choices) {
    std::string out;
    for (std::size_t i = 0; i < choices.size(); ++i) {
        if (i) out += i + 1 == choices.size() ? " or " : ", ";
        out += format_value(choices[i]);
    }
    return out;
}

// The range and choices a value must keep to; "" when it does.
std::string check_bounds(const ScriptParameter& p, const Value& v) {
    if (p.min && v.as_number() < *p.min)
        return fmt::format("{} is below the minimum, {}", format_value(v), format_number(*p.min));
    if (p.max && v.as_number() > *p.max)
        return fmt::format("{} is above the maximum, {}", format_value(v), format_number(*p.max));
    if (p.choices.empty()) return {};
    for (const Value& choice : p.choices)
        if (values_equal(choice, v)) return {};
    return fmt::format("{} is not one of the choices, {}", format_value(v), list_choices(p.choices));
}

}  // namespace

std::optional<ParameterSetting> parse_parameter_setting(std::string_view argument) {
    std::size_t equals = argument.find('=');
    if (equals == std::string_view::npos) return std::nullopt;
    std::string_view name = argument.substr(0, equals);
    while (!name.empty() && name.back() == ' ') name.remove_suffix(1);
    if (!is_name(name)) return std::nullopt;
    return ParameterSetting{std::string(name), std::string(argument.substr(equals + 1))};
}

std::vector<std::string> declared_parameters(const Program& program) {
    std::vector<std::string> names;
    for (const Stmt& stmt : program.statements)
        if (const auto* param = std::get_if<ParamStmt>(&stmt.node)) names.push_back(param->name);
    return names;
}

std::string check_parameter_declaration(const ScriptParameter& p) {
    if (!is_plain_data(p.default_value))
        return fmt::format("a parameter's default must be a number, a bool, a string or a vector of them, "
                           "not a {}",
                           p.default_value.type_name());
    if ((p.min || p.max) && !p.default_value.is_number())
        return fmt::format("min and max are for numbers; `{}` is {}", p.name, describe_shape(p.default_value));
    if (p.min && p.max && *p.min > *p.max)
        return fmt::format("the minimum, {}, is above the maximum, {}", format_number(*p.min), format_number(*p.max));
    for (const Value& choice : p.choices)
        if (!same_shape(p.default_value, choice))
            return fmt::format("the choice {} is not {}, as the default is", format_value(choice),
                               describe_shape(p.default_value));
    std::string bounds = check_bounds(p, p.default_value);
    return bounds.empty() ? bounds : "the default " + bounds;
}

std::string check_parameter_value(const ScriptParameter& p, const Value& value) {
    if (!same_shape(p.default_value, value))
        return fmt::format("`{}` takes {}, as its default {} is; this is {}", p.name,
                           describe_shape(p.default_value), format_value(p.default_value),
                           describe_shape(value));
    return check_bounds(p, value);
}

}  // namespace imp
