#pragma once
// A shape: an implicit field f (f < 0 inside) held as a node of a shared expression
// graph, plus what the library knows about it without evaluating: a conservative
// box, and for quadrics the exact matrix, so transforms keep them exact.

#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <glm/glm.hpp>

#include "field/graph.hpp"

namespace imp {

// An axis-aligned box; a side at +-infinity is open (the shape extends without end).
struct Bounds {
    glm::dvec3 lo{-std::numeric_limits<double>::infinity()};
    glm::dvec3 hi{std::numeric_limits<double>::infinity()};

    static Bounds everything() { return {}; }
    static Bounds box(glm::dvec3 lo, glm::dvec3 hi) { return {lo, hi}; }
    static Bounds nothing();
    bool is_bounded() const;
    bool is_empty() const;
    // The open sides, as "x, -z" style text ("" when bounded).
    std::string open_axes() const;
    Bounds united(const Bounds& o) const;
    Bounds intersected(const Bounds& o) const;
    Bounds padded(double d) const;
};

struct CopyPattern;

struct Shape {
    std::shared_ptr<Graph> graph;
    NodeId node = kNoNode;
    Bounds bounds;                       // conservative: f >= 0 outside it
    // How fast f grows away from `bounds`: outside the box, f(p) >= growth * (the
    // distance from p to the box). 1 for exact distances, 0 when nothing is known.
    // It is what lets offsets and blends, which move the surface outwards by a field
    // value, turn that value into a sound padding of the box.
    double growth = 0.0;
    std::optional<glm::dmat4> quadric;   // f = p^T Q p exactly, when known
    std::optional<Bounds> meshing_box;   // set by bounded(): where to mesh
    // Set by polar_array and repeat when their copies stay apart (copy_pattern.hpp).
    std::shared_ptr<const CopyPattern> copies;
    std::string kind;                    // "sphere", "union", "quadric", ... for summaries
};

// Raised for arguments no shape can be made from (a negative radius, a singular
// matrix, an asymmetric quadric). The message names the argument and its value.
class ShapeError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// The box grown by `reach` field units, for a shape whose field grows at `growth`:
// what offsets and blends (which move the surface out by at most `reach`) use.
// Without a known growth rate the result is everything.
Bounds grown_bounds(const Bounds& box, double growth, double reach);

}  // namespace imp
