#pragma once
// Fewer, larger triangles where the surface is flat or gently curved, every point of
// the mesh staying within a tolerance of the surface.
//
//   SimplifyReport r = simplify_mesh(result.mesh, result.vertex_tapes, tape,
//                                    SimplifyOptions{.tolerance = 0.05 * cell, .cell = cell});
//
// The mesh is simplified by half-edge collapses (collapse_rules.hpp): a vertex goes
// into one of its neighbours and nothing moves, so every vertex left is one the mesher
// placed on the surface, with its normal, and the curvature evaluated there is the
// surface's. A collapse is made only where the rules allow it (the mesh stays a closed
// oriented 2-manifold of the same topology, no triangle turns over or becomes a
// sliver, corners stay and crease vertices slide only along their crease) and its new
// triangles stay within the tolerance. Vertices only ever go, so none come closer
// together than the mesher left them.
//
// Each triangle carries a bound on how far it strays from the surface: for the
// mesher's, the sagitta their corners' normals show, or, where a corner is on a sharp
// feature, what the field says at points on it. A collapse whose old triangles' bounds
// plus the removed vertex's height over the new ones stay within the tolerance needs
// no more (the new fan and the old one span the same ring, and part no further than
// the removed vertex does); the field measures the others (collapse_samples.hpp).
//
// The mesh is cut into cubes of 64 cells, simplified apart on all cores: a collapse
// there may only read and write triangles whose corners all lie in its cube. A second
// pass with the cubes shifted by half their size takes what lay on their borders, and
// a last one on one thread what is left. In a cube the vertices are taken one at a
// time: those the bounds let go collapse at once, those the field must measure wait,
// with their fans locked, and are measured together. Each cube's work depends on the
// cube alone, so the mesh is the same for any thread count.
//
// The mesh comes back compacted: the vertices left, in their old order, and their
// triangles, in their old order. `runs` (MeshResult::vertex_tapes) is renumbered to
// match, runs left without vertices dropped.

#include <cstddef>
#include <optional>
#include <vector>

#include "field/shape.hpp"
#include "mesh/mesh.hpp"
#include "mesh/mesher.hpp"
#include "tape/tape.hpp"

namespace imp {

struct SimplifyOptions {
    double tolerance = 0.0;      // world units; 0: the mesh stays as it is
    double cell = 0.0;           // the mesher's cell (MeshStats::cell_size): the sampling's scale
    std::optional<Bounds> cap;   // as MeshOptions::cap: the field is capped by this box
    int threads = 0;             // 0: all cores
    // Only where the mesh is flat, what `imp mesh` does by default. A triangle is flat
    // where one of its corners' normals is its own, to kFlatAngle (collapse_rules.hpp);
    // a vertex may go where its triangles and its neighbours' are all flat and its own
    // lie in one plane, or two (a crease between flat faces). So every triangle made
    // has corners with the flat face's curvature, and colours stay as they were; the
    // bands along creases stay about as narrow as they were (CollapseMesh::keep_bands),
    // and so does the shading. The rest of the mesh is neither read nor changed. A mesh
    // with under kFlatShare of its triangles' corners agreeing in their normals is left
    // as it is, at the cost of one pass over its triangles.
    bool flat_only = false;
};

inline constexpr double kFlatShare = 0.01;

struct SimplifyReport {
    std::size_t collapses = 0;
    std::size_t points_evaluated = 0;   // field samples on triangles
    double seconds = 0.0;               // wall clock
};

// `tape` is the mesher's; `runs` as MeshResult::vertex_tapes (or empty: the whole
// tape everywhere). The mesh must be closed, as the mesher makes it for a shape that
// closes inside its box: vertices whose triangles do not form one disc stay. Throws
// std::invalid_argument for a negative or non-finite tolerance, a cell size that is
// not positive (with a tolerance), a negative thread count, or a mesh whose normals
// do not match its vertices.
SimplifyReport simplify_mesh(Mesh& mesh, std::vector<VertexTapeRun>& runs, const Tape& tape,
                             const SimplifyOptions& options);

}  // namespace imp
