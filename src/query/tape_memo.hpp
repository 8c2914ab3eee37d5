#pragma once
// Compiled tapes for shapes, kept so that repeated queries on the same shape (a script
// asking value, grad and curvature at many points) compile it once. The interpreter
// owns one for its builtins' queries; whoever else queries shapes repeatedly may keep
// its own. Keyed by (graph, node): graphs are append-only, so a node never changes
// meaning while its graph lives. Safe to call from several threads.

#include <cstddef>
#include <list>
#include <memory>
#include <mutex>

#include "field/shape.hpp"
#include "tape/tape.hpp"

namespace imp {

// The tape of s.node on s.graph, compiled afresh. Throws QueryError for a shape
// without a field.
Tape compile_tape(const Shape& s);

class TapeMemo {
public:
    // compile_tape(s), compiled on the first call for s and kept while it is among the
    // most recently used.
    std::shared_ptr<const Tape> tape_for(const Shape& s);

    std::size_t size() const;   // tapes kept
    void clear();

private:
    struct Entry {
        std::weak_ptr<Graph> graph;   // weak, so the memo never keeps a script's graph alive
        const Graph* address;
        NodeId node;
        std::shared_ptr<const Tape> tape;
    };
    mutable std::mutex mutex_;
    std::list<Entry> entries_;   // most recently used first
};

}  // namespace imp
