#pragma once
// Shapes built on different graphs (two scripts, two tests) can still be combined:
// adopting copies a shape's subgraph into another graph, hash-consed there.

#include <memory>

#include "field/shape.hpp"

namespace imp {

// The node of `root` (a node of `from`) rebuilt in `into`.
NodeId copy_subgraph(const Graph& from, NodeId root, Graph& into);

// s itself when it already lives on g, otherwise a copy of s on g.
Shape adopt(const Shape& s, const std::shared_ptr<Graph>& g);

}  // namespace imp
