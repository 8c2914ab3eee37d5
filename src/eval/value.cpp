#include "eval/value.hpp"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "base/memory_budget.hpp"
#include "base/text.hpp"

namespace imp {

std::string_view type_name(ValueType type) {
    switch (type) {
    case ValueType::Nil: return "nil";
    case ValueType::Number: return "number";
    case ValueType::Bool: return "bool";
    case ValueType::String: return "string";
    case ValueType::Vector: return "vector";
    case ValueType::Function: return "function";
    case ValueType::Field: return "field";
    case ValueType::Shape: return "shape";
    case ValueType::Profile: return "profile";
    }
    return "value";
}

Value Value::number(double v) {
    Value out;
    out.data_ = v;
    return out;
}

Value Value::boolean(bool v) {
    Value out;
    out.data_ = v;
    return out;
}

namespace {

std::uint32_t nesting_of(const std::vector<Value>& items) {
    std::uint32_t deepest = 0;
    for (const Value& v : items) deepest = std::max(deepest, v.vector_depth());
    if (deepest >= kMaxVectorNesting)
        throw LimitExceeded(fmt::format("vectors nest more than {} deep here; imp stops there so that "
                                        "printing and comparing them stays quick",
                                        kMaxVectorNesting));
    return deepest + 1;
}

}  // namespace

StringData::StringData(std::string s) : text(std::move(s)), charged(sizeof(StringData) + heap_bytes(text)) {
    charge_memory(charged);
}

StringData::~StringData() { release_memory(charged); }

VectorData::VectorData(std::vector<Value> v)
    : items(std::move(v)), charged(sizeof(VectorData) + items.capacity() * sizeof(Value)), depth(nesting_of(items)) {
    charge_memory(charged);
}

VectorData::~VectorData() { release_memory(charged); }

Value Value::string(std::string v) {
    Value out;
    out.data_ = std::make_shared<const StringData>(std::move(v));
    return out;
}

Value Value::vector(std::vector<Value> items) {
    Value out;
    out.data_ = std::make_shared<const VectorData>(std::move(items));
    return out;
}

Value Value::vec3(glm::dvec3 v) {
    return vector({number(v.x), number(v.y), number(v.z)});
}

Value Value::function(std::shared_ptr<const Function> f) {
    Value out;
    out.data_ = std::move(f);
    return out;
}

Value Value::field(Field f) {
    Value out;
    out.data_ = std::move(f);
    return out;
}

Value Value::shape(Shape s) {
    Value out;
    out.data_ = std::make_shared<const Shape>(std::move(s));
    return out;
}

Value Value::profile(Profile p) {
    Value out;
    out.data_ = std::make_shared<const Profile>(std::move(p));
    return out;
}

std::optional<glm::dvec3> Value::to_vec3() const {
    if (!is_vector()) return std::nullopt;
    const auto& items = as_vector();
    if (items.size() != 3) return std::nullopt;
    for (const Value& v : items)
        if (!v.is_number()) return std::nullopt;
    return glm::dvec3(items[0].as_number(), items[1].as_number(), items[2].as_number());
}

std::string format_number(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    if (v == 0.0) return "0";   // also -0, which would only confuse
    // The shortest digits that read back exactly, written out in full (100000, 0.0001)
    // unless the decimal exponent is below -4 or at least 16 (1e-05, 1e+16), as Python
    // writes them: counts and sizes read as the numbers they are.
    char buffer[64];
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::scientific);
    std::string_view scientific(buffer, static_cast<std::size_t>(end - buffer));
    int exponent = 0;
    std::string_view digits = scientific.substr(scientific.find('e') + 1);
    std::from_chars(digits.data() + (digits[0] == '+' ? 1 : 0), digits.data() + digits.size(), exponent);
    if (exponent < -4 || exponent >= 16) return std::string(scientific);
    auto fixed = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed);
    return std::string(buffer, fixed.ptr);
}

namespace {

std::string point_text(glm::dvec3 p) {
    return "[" + format_number(p.x) + ", " + format_number(p.y) + ", " + format_number(p.z) + "]";
}

std::string point_text(glm::dvec2 p) { return "[" + format_number(p.x) + ", " + format_number(p.y) + "]"; }

std::string kind_and_nodes(const Shape& s, const char* what) {
    std::string out = (s.kind.empty() ? std::string("unnamed") : s.kind) + " " + what + ", ";
    std::size_t nodes = s.graph && s.node != kNoNode ? s.graph->count_reachable(s.node) : 0;
    return out + std::to_string(nodes) + (nodes == 1 ? " node, " : " nodes, ");
}

}  // namespace

std::string shape_summary(const Shape& s) {
    std::string out = kind_and_nodes(s, "shape");
    if (s.bounds.is_empty()) out += "empty";
    else if (s.bounds.is_bounded()) out += "bounds [" + point_text(s.bounds.lo) + ", " + point_text(s.bounds.hi) + "]";
    else out += "unbounded (" + s.bounds.open_axes() + ")";
    return out;
}

std::string profile_summary(const Profile& p) {
    const Shape& s = p.region;
    std::string out = kind_and_nodes(s, "profile");
    Bounds plane = s.bounds;
    plane.lo.z = plane.hi.z = 0.0;
    if (plane.is_empty()) out += "empty";
    else if (plane.is_bounded())
        out += "bounds [" + point_text(glm::dvec2(plane.lo)) + ", " + point_text(glm::dvec2(plane.hi)) + "]";
    else out += "unbounded (" + plane.open_axes() + ")";
    return out;
}

namespace {

std::string format_item(const Value& v);

// Appends in place, so that nested vectors print in time linear in their text.
void append_value(std::string& out, const Value& v) {
    if (!v.is_vector()) {
        out += format_item(v);
        return;
    }
    out += '[';
    const auto& items = v.as_vector();
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i) out += ", ";
        append_value(out, items[i]);
    }
    out += ']';
}

std::string format_item(const Value& v) {
    switch (v.type()) {
    case ValueType::Nil: return "nil";
    case ValueType::Number: return format_number(v.as_number());
    case ValueType::Bool: return v.as_bool() ? "true" : "false";
    case ValueType::String: return quoted_literal(v.as_string());
    case ValueType::Vector: break;
    case ValueType::Function: {
        const Function& f = v.as_function();
        return (f.is_builtin() ? "<builtin " : "<function ") + f.name + ">";
    }
    case ValueType::Field: {
        const Field& f = v.as_field();
        std::size_t nodes = f.graph->count_reachable(f.node);
        return "<field, " + std::to_string(nodes) + (nodes == 1 ? " node>" : " nodes>");
    }
    case ValueType::Shape: return "<" + shape_summary(v.as_shape()) + ">";
    case ValueType::Profile: return "<" + profile_summary(v.as_profile()) + ">";
    }
    return "?";
}

}  // namespace

std::string format_value(const Value& v) {
    std::string out;
    append_value(out, v);
    return out;
}

std::string display_value(const Value& v) {
    if (v.is_string()) return v.as_string();
    if (v.is_shape()) return shape_summary(v.as_shape());
    if (v.is_profile()) return profile_summary(v.as_profile());
    return format_value(v);
}

bool values_equal(const Value& a, const Value& b) {
    if (a.type() != b.type()) return false;
    switch (a.type()) {
    case ValueType::Nil: return true;
    case ValueType::Number: return a.as_number() == b.as_number();
    case ValueType::Bool: return a.as_bool() == b.as_bool();
    case ValueType::String: return a.as_string() == b.as_string();
    case ValueType::Vector: {
        const auto& x = a.as_vector();
        const auto& y = b.as_vector();
        if (x.size() != y.size()) return false;
        for (std::size_t i = 0; i < x.size(); ++i)
            if (!values_equal(x[i], y[i])) return false;
        return true;
    }
    case ValueType::Function: return a.function_ptr() == b.function_ptr();
    case ValueType::Field:
        return a.as_field().graph == b.as_field().graph && a.as_field().node == b.as_field().node;
    case ValueType::Shape:
        return a.as_shape().graph == b.as_shape().graph && a.as_shape().node == b.as_shape().node;
    case ValueType::Profile:
        return a.as_profile().region.graph == b.as_profile().region.graph &&
               a.as_profile().region.node == b.as_profile().region.node;
    }
    return false;
}

}  // namespace imp
