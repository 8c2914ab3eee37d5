#include "field/offsets.hpp"

#include <algorithm>

#include "field/field_builders.hpp"
#include "field/quadrics.hpp"

namespace imp {

Shape offset_shape(const Shape& a, double d) {
    build::require_finite(d, "offset distance");
    Graph& g = *a.graph;
    Shape out = build::make_shape(a.graph, g.sub(a.node, g.constant(d)),
                                  grown_bounds(a.bounds, a.growth, d), a.growth, "offset");
    if (a.quadric) {
        glm::dmat4 q = *a.quadric;
        q[3][3] -= d;
        out.quadric = q;
        out.node = quadric_node(g, q);
        const QuadricBox exact = quadric_box(q);
        if (exact.bounds.is_bounded() || exact.bounds.is_empty()) {
            out.bounds = exact.bounds;
            out.growth = exact.growth;
        }
    }
    out.meshing_box = a.meshing_box;
    return out;
}

Shape shell_shape(const Shape& a, double t) {
    build::require_positive(t, "thickness");
    Graph& g = *a.graph;
    // Outside the padded box f > t/2, so |f| = f there and the growth rate carries over.
    Shape out = build::make_shape(a.graph, g.sub(g.abs(a.node), g.constant(t / 2.0)),
                                  grown_bounds(a.bounds, a.growth, t / 2.0), a.growth, "shell");
    out.meshing_box = a.meshing_box;
    return out;
}

}  // namespace imp
