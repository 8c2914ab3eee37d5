#pragma once
// An enum's names as one table (clox's tables are the model), from which parsing,
// naming and the list of names in messages all come, so that they never disagree.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace imp {

template <typename E>
struct NamedValue {
    std::string_view name;
    E value;
};

template <typename E>
std::optional<E> value_named(std::span<const NamedValue<E>> table, std::string_view name) {
    for (const NamedValue<E>& entry : table)
        if (entry.name == name) return entry.value;
    return std::nullopt;
}

template <typename E>
std::string_view name_of(std::span<const NamedValue<E>> table, E value) {
    for (const NamedValue<E>& entry : table)
        if (entry.value == value) return entry.name;
    return "?";
}

template <typename E>
std::vector<std::string> names_in(std::span<const NamedValue<E>> table) {
    std::vector<std::string> names;
    for (const NamedValue<E>& entry : table) names.emplace_back(entry.name);
    return names;
}

// "a, b, c".
template <typename E>
std::string joined_names(std::span<const NamedValue<E>> table) {
    std::string out;
    for (const NamedValue<E>& entry : table) out += (out.empty() ? "" : ", ") + std::string(entry.name);
    return out;
}

}  // namespace imp
