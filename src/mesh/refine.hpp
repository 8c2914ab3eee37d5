#pragma once
// Vertex refinement: linear interpolation of the sampled values gives a first guess
// of where the field crosses zero on a cell edge, and a few safeguarded steps move it
// onto the surface. A brick's edges are refined together, in float batches (a regula
// falsi step on values, then Newton steps on values and gradients); the few that do
// not settle that way go through refine_edge_root, Newton on the exact double field.

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/mesh_field.hpp"

namespace imp {

struct EdgeRoot {
    double s = 0.0;      // 0 at the inside end, 1 at the outside end
    Gradient field;      // value and gradient at the returned point
    int evaluations = 0; // field evaluations it took (float batch lanes and double calls)
    bool in_double = false;   // settled by refine_edge_root rather than in float
};

// Finds the crossing on the segment from `inside` (sampled value v_in < 0) to
// `outside` (v_out >= 0, or NaN). Stops once |f| <= tolerance * |grad f|, or when the
// bracket has shrunk to nothing. The result always lies on the segment, even where
// the double field disagrees with the sampled signs.
EdgeRoot refine_edge_root(MeshField& field, glm::dvec3 inside, glm::dvec3 outside,
                          float v_in, float v_out, double tolerance);

// A cell edge whose crossing is wanted.
// Newton steps along the exact gradient from `start`, each clamped to the box
// [lo, hi], until within `tolerance` of the surface, after `steps`, or where a step
// stalls or the field is not finite: where a dual vertex settles inside its cell.
struct SettledPoint {
    glm::dvec3 position{0.0};
    glm::dvec3 gradient{0.0};   // the last evaluated: at position, or one step before where the steps ran out
    int evaluations = 0;
};
SettledPoint settle_in_box(MeshField& field, glm::dvec3 start, glm::dvec3 lo, glm::dvec3 hi, double tolerance,
                           int steps);

struct EdgeCrossing {
    glm::dvec3 inside, outside;   // ends, with sampled values v_in < 0 and v_out >= 0 (or NaN)
    float v_in = -1.0f, v_out = 1.0f;
};

struct RootTolerance {
    // Float steps stop within this distance of the surface (world units), or within
    // two float ulps of the point's largest coordinate where that is coarser: float
    // positions cannot do better, and that is what the mesh stores.
    double batch = 1e-5;
    double exact = 1e-6;   // refine_edge_root's tolerance, for the edges float leaves
};

// Per-thread memory for refine_edge_roots, so bricks do not allocate.
struct RootScratch {
    std::vector<double> s, lo, hi;
    std::vector<float> f_lo, f_hi;
    std::vector<std::uint32_t> active, next;
    std::vector<float> xs, ys, zs, value, gx, gy, gz;
};

// Refines every edge of `edges` into roots[i]. What roots[i] becomes depends on
// edges[i] alone (never on the other edges in the batch), so bricks that share an
// edge place its vertex identically.
void refine_edge_roots(MeshField& field, std::span<const EdgeCrossing> edges,
                       std::span<EdgeRoot> roots, const RootTolerance& tolerance,
                       RootScratch& scratch);

}  // namespace imp
