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
    {"gradient", "grad"},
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

namespace {

bool is_coordinate(const Builtin& builtin) { return builtin.category == "fields" && builtin.is_constant; }

// "coordinate field", "builtin constant", "builtin function".
std::string_view builtin_kind(const Builtin& builtin) {
    return is_coordinate(builtin) ? "coordinate field" : builtin.is_constant ? "builtin constant" : "builtin function";
}

}  // namespace

Diagnostic shadowing_warning(std::string_view name, Span span, const Binding& outer, const Builtin* builtin,
                             std::string_view construct) {
    std::string_view meaning = construct == "for" ? "the loop variable" : "this binding";
    if (builtin) {
        std::string instead = is_coordinate(*builtin) ? fmt::format(", not the {} coordinate", name) : "";
        return Diagnostic::warning(span, fmt::format("`{0}` hides the {1} `{0}` inside this `{2}`: there `{0}` means "
                                                     "{3}{4}; choose another name to keep the {5}",
                                                     name, builtin_kind(*builtin), construct, meaning, instead,
                                                     is_coordinate(*builtin) ? "coordinate" : "builtin"));
    }
    Diagnostic d = Diagnostic::warning(span, fmt::format("`{0}` shadows the outer `{0}` inside this `{1}`: there `{0}` "
                                                         "means {2}; choose another name to use both",
                                                         name, construct, meaning));
    if (outer.span.has_file()) d.notes.push_back(Diagnostic::note(outer.span, fmt::format("the outer `{}` is defined here", name)));
    return d;
}

Diagnostic hidden_builtin_warning(const Builtin& builtin, Span span) {
    bool coordinate = is_coordinate(builtin);
    std::string_view what = builtin_kind(builtin);
    std::string instead = coordinate ? fmt::format(", not the {} coordinate", builtin.name) : "";
    return Diagnostic::warning(span, fmt::format("`{0}` hides the {1} `{0}`: from here on `{0}` means this "
                                                 "binding{2}; choose another name to keep the {3}",
                                                 builtin.name, what, instead,
                                                 coordinate ? "coordinate" : "builtin"));
}

}  // namespace imp
