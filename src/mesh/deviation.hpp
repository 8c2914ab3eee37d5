#pragma once
// How far a mesh strays from its surface: the largest |f| / |grad f| over each
// triangle's edge midpoints and centroid (its corners lie on the surface), in world
// units. For a distance field, and for the min and max of distances at their sharp
// edges, that is the distance to the surface. Measured in float batches on the tapes
// the mesher simplified for each region; for --stats and the benchmarks.

#include <optional>
#include <span>

#include "mesh/mesh.hpp"
#include "mesh/mesher.hpp"
#include "tape/tape.hpp"

namespace imp {

// `runs` as MeshResult::vertex_tapes (a triangle takes its first corner's run, or
// `tape` where a point lies outside that run's box); empty: `tape` everywhere. `cap` as
// MeshOptions::cap: the field measured is the capped one, whose zero the mesh follows
// on the box's faces too. Runs on TBB, in the caller's task arena.
double largest_deviation(const Mesh& mesh, const Tape& tape, std::span<const VertexTapeRun> runs,
                         std::optional<Bounds> cap = std::nullopt);

}  // namespace imp
