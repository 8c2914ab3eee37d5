#pragma once
// What the interpreter's messages about names add to help the reader: where a name
// used too early is defined, imp's name for a builtin that other tools call
// differently, and the warning for a binding that hides a builtin.

#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

#include "eval/builtin_registry.hpp"
#include "eval/environment.hpp"
#include "parse/ast.hpp"
#include "source/diagnostic.hpp"

namespace imp {

// imp's name for what other modelling tools call `name` (translate: move), if any.
std::optional<std::string_view> imp_name_for(std::string_view name);

// The statements of a program that bind names (with `=` or `fn`), by name: the first
// for each, so that a name used too early can be told apart from one never defined.
class Definitions {
public:
    explicit Definitions(const Program& program);
    const Stmt* find(std::string_view name) const;

private:
    std::unordered_map<std::string_view, const Stmt*> first_;
};

// The message for `name`, bound in no scope visible from `env`. `pending` is a
// definition of it in the file being run that has not run yet (`pending_is_running`:
// it is the statement running now, whose value uses the name).
std::string unknown_name_message(std::string_view name, const Environment& env, const Stmt* pending,
                                 bool pending_is_running, const SourceMap& sources);

// The warning for a binding of `builtin`'s name at `span`, which hides the builtin.
Diagnostic hidden_builtin_warning(const Builtin& builtin, Span span);

// The warning for a local binding of `name` at `span`, made by `construct` (`let`,
// `for`), which hides `outer`: a builtin (then `builtin` is it) or a binding of an
// enclosing scope.
Diagnostic shadowing_warning(std::string_view name, Span span, const Binding& outer, const Builtin* builtin,
                             std::string_view construct);

}  // namespace imp
