#pragma once
// Shapes from fields the user writes: any expression in x, y, z (already a node of
// the graph), and the gyroid sheet. Nothing is known about where such a field is
// negative, so their boxes are everything until a query tightens them.

#include <memory>

#include "field/shape.hpp"

namespace imp {

// The field given by `node` of g, as it is.
Shape make_field_shape(std::shared_ptr<Graph> g, NodeId node);

// A triply periodic gyroid sheet: with s = 2 pi / period,
//   g(p) = sin(sx) cos(sy) + sin(sy) cos(sz) + sin(sz) cos(sx)
//   f(p) = |g(p)| / s - thickness / 2
// The division by s makes the wall about `thickness` thick in world units.
Shape make_gyroid(std::shared_ptr<Graph> g, double period, double thickness);

}  // namespace imp
