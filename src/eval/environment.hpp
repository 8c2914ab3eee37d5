#pragma once
// A scope: names bound to values, with a parent scope to look further in. The
// builtins live in the outermost scope, each file has one scope, and each call of a
// user function gets one for its parameters.
//
// Bindings are kept in order so that a REPL session can undo a failed statement by
// truncating its scope back to the size it had.

#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "eval/value.hpp"
#include "source/source.hpp"

namespace imp {

using ModuleId = std::uint32_t;
inline constexpr ModuleId kNoModule = ~ModuleId{0};

struct Binding {
    std::string name;
    Value value;
    Span span;                        // where it was defined (a builtin: no file)
    ModuleId origin = kNoModule;      // the file that defined it (kept through imports)
    // The definition failed; using the name stops quietly (the failure was reported).
    bool poisoned = false;
};

class Environment {
public:
    explicit Environment(std::shared_ptr<Environment> parent = nullptr) : parent_(std::move(parent)) {}

    // Looks in this scope only / in this scope and then its parents.
    const Binding* find_local(std::string_view name) const;
    const Binding* find(std::string_view name) const;
    // Adds a binding. A name bound again (only REPL sessions allow it) hides the older
    // binding until truncate() removes the newer one.
    void define(Binding binding);

    // In the order they were made; a name bound again appears once per binding.
    const std::vector<Binding>& bindings() const { return bindings_; }
    std::size_t size() const { return bindings_.size(); }
    // Distinct names bound here (a name bound again counts once).
    std::size_t name_count() const;
    void truncate(std::size_t size);
    void clear();
    const std::shared_ptr<Environment>& parent() const { return parent_; }

    // The names visible from here worth comparing with the unknown `name` for "did you
    // mean": all of a small scope's, and from a large scope the newest few of about
    // the same length that share the first or the last letter, found in an index so
    // that the cost does not grow with the scope.
    std::vector<std::string> suggestion_candidates(std::string_view name) const;

private:
    std::shared_ptr<Environment> parent_;
    std::vector<Binding> bindings_;
    // Only large scopes get an index; parameter scopes are searched linearly.
    std::unordered_map<std::string, std::size_t> index_;
    // Binding positions, in order, by (length, first or last letter); see
    // suggestion_candidates.
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> similar_;
    static constexpr std::size_t kIndexFrom = 8;
    static constexpr std::size_t kCandidatesPerBucket = 32;

    void index_binding(std::size_t position);
};

}  // namespace imp
