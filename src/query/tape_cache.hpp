#pragma once
// Compiled tapes for shapes, kept so that repeated queries on the same shape (a
// script asking value, grad and curvature at many points) compile it once.
// Keyed by (graph, node): graphs are append-only, so a node never changes meaning
// while its graph lives. Safe to call from several threads.

#include <memory>

#include "field/shape.hpp"
#include "tape/tape.hpp"

namespace imp {

// The tape of s.node on s.graph. Throws QueryError for a shape without a graph.
std::shared_ptr<const Tape> tape_for(const Shape& s);

// How many tapes are cached (for tests), and a way to drop them all.
std::size_t cached_tape_count();
void clear_tape_cache();

}  // namespace imp
