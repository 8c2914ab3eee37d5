#include "cli/parameters_json.hpp"

#include <cmath>

namespace imp::cli {

namespace {

nlohmann::json value_json(const Value& v) {
    if (v.is_number()) return std::isfinite(v.as_number()) ? nlohmann::json(v.as_number()) : nlohmann::json();
    if (v.is_bool()) return v.as_bool();
    if (v.is_string()) return v.as_string();
    nlohmann::json items = nlohmann::json::array();
    for (const Value& item : v.as_vector()) items.push_back(value_json(item));
    return items;
}

}  // namespace

nlohmann::json parameters_json(const std::vector<ScriptParameter>& parameters, const SourceMap& sources) {
    nlohmann::json list = nlohmann::json::array();
    for (const ScriptParameter& p : parameters) {
        nlohmann::json entry{{"name", p.name},
                             {"type", std::string(p.default_value.type_name())},
                             {"value", value_json(p.value)},
                             {"default", value_json(p.default_value)},
                             {"text", format_value(p.value)},
                             {"set", p.set},
                             {"description", p.description}};
        if (p.min) entry["min"] = *p.min;
        if (p.max) entry["max"] = *p.max;
        if (!p.choices.empty()) {
            nlohmann::json choices = nlohmann::json::array();
            for (const Value& c : p.choices) choices.push_back(value_json(c));
            entry["choices"] = choices;
        }
        if (p.span.has_file()) {
            LineCol at = sources.file(p.span.file).location(p.span.begin);
            entry["line"] = at.line;
            entry["column"] = at.column;
        }
        list.push_back(entry);
    }
    return {{"parameters", list}};
}

}  // namespace imp::cli
