#include "eval/name_hints.hpp"

#include <fmt/format.h>

#include "source/suggest.hpp"

namespace imp {

namespace {

struct Alias {
    std::string_view other;   // as OpenSCAD, shader code or a CAD kernel writes it
    std::string_view imp;
};

// Only names too far from imp's for "did you mean" to find them.
constexpr Alias kAliases[] = {
    {"translate", "move"},    {"cube", "box"},     {"cuboid", "box"},
    {"power", "pow"},         {"magnitude", "length"}, {"norm", "length"},
    {"subtract", "difference"}, {"smin", "smooth_union"}, {"echo", "print"},
};

}  // namespace

std::optional<std::string_view> imp_name_for(std::string_view name) {
    for (const Alias& a : kAliases)
        if (a.other == name) return a.imp;
    return std::nullopt;
}

Definitions::Definitions(const Program& program) {
    for (const Stmt& stmt : program.statements)
        if (auto binder = binder_of(stmt)) first_.emplace(binder->name, &stmt);
}

const Stmt* Definitions::find(std::string_view name) const {
    auto it = first_.find(name);
    return it == first_.end() ? nullptr : it->second;
}

std::string unknown_name_message(std::string_view name, const Environment& env, const Stmt* pending,
                                 bool pending_is_running, const SourceMap& sources) {
    if (pending && pending_is_running)
        return fmt::format("`{}` is used in its own definition; a binding can use only names defined "
                           "before it",
                           name);
    if (pending) {
        Span at = binder_of(*pending)->name_span;
        return fmt::format("`{}` is used before it is defined: its definition at {} comes later; "
                           "move it above this use",
                           name, describe_location(sources, at));
    }
    // A name too long for a suggestion is cut short, so the message stays readable.
    std::string message = name.size() > kMaxSuggestedLength
                              ? fmt::format("unknown name `{}...` ({} characters)", name.substr(0, kMaxSuggestedLength), name.size())
                              : fmt::format("unknown name `{}`", name);
    if (auto other = imp_name_for(name); other && env.find(*other))
        return message + fmt::format("; imp calls it `{}`", *other);
    if (auto near = nearest_name(name, env.suggestion_candidates(name))) message += fmt::format("; did you mean `{}`?", *near);
    return message;
}

Diagnostic hidden_builtin_warning(const Builtin& builtin, Span span) {
    bool coordinate = builtin.category == "fields" && builtin.is_constant;
    std::string_view what = coordinate ? "coordinate field" : builtin.is_constant ? "builtin constant" : "builtin function";
    std::string instead = coordinate ? fmt::format(", not the {} coordinate", builtin.name) : "";
    return Diagnostic::warning(span, fmt::format("`{0}` hides the {1} `{0}`: from here on `{0}` means this "
                                                 "binding{2}; choose another name to keep the {3}",
                                                 builtin.name, what, instead,
                                                 coordinate ? "coordinate" : "builtin"));
}

}  // namespace imp
