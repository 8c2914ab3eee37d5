#pragma once
// Curvature at mesh vertices, for colouring and for the values a file stores: double
// jets evaluated in batches on all cores (on the tapes the mesher simplified for each
// region, where given), turned into curvatures by the query library's formulas. Each
// value is the point query's at the vertex's stored position; float jets are not
// enough, as curvature divides second derivatives that cancel near faces and blends.
//
// A vertex on a crease (an edge or corner of CSG) takes its sharpest side's
// curvature, as the point query does; with a cell size, a singular vertex's (a cone's
// apex) is scaled to what the mesh resolves (query/creases.hpp). The batch marks the
// points where a min, max or abs is nearly tied, and only those are searched for
// creases, one by one.

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "color/color_by.hpp"
#include "base/huge_pages.hpp"
#include "mesh/mesher.hpp"
#include "query/curvature.hpp"
#include "query/surface_feature.hpp"
#include "tape/tape.hpp"

namespace imp {

// Entry i is the chosen curvature at points[i], NaN where it is undefined there (the
// gradient vanishes or is not finite, or there are no second derivatives): the point
// query's, crease rule included. `threads` as MeshOptions::threads (0: all cores). A
// value per vertex of a fine mesh is MBs, written once: in huge pages.
HugePageVector<double> vertex_curvatures(const Tape& tape, std::span<const glm::vec3> points,
                                      CurvatureKind kind, int threads = 0);

// The same, each run of points through its own tape (MeshResult::vertex_tapes for the
// mesh's positions): the points of a run that lie in its box take its tape, which
// there equals `tape`; the few outside (rounded to float past the box) take `tape`.
HugePageVector<double> vertex_curvatures(const Tape& tape, std::span<const glm::vec3> points,
                                         std::span<const VertexTapeRun> runs, CurvatureKind kind,
                                         int threads = 0);

// Curvature values and where each vertex lies, one entry per vertex each.
struct VertexCurvatures {
    HugePageVector<double> values;             // NaN where undefined
    HugePageVector<SurfaceFeature> features;
};

// As above, on a mesh of cell size `cell` (> 0): edge and corner vertices as the point
// query has them, and singular ones marked, their curvature scaled down to the mesh's
// resolution (undefined ones stay NaN). Smooth vertices' values are those above, bit
// for bit. Throws std::invalid_argument unless cell is positive and finite.
VertexCurvatures vertex_curvatures_and_features(const Tape& tape, std::span<const glm::vec3> points,
                                                std::span<const VertexTapeRun> runs, CurvatureKind kind,
                                                double cell, int threads = 0);

// What --color asks for at each vertex of a mesh, on the tapes the mesher simplified
// for each region and at its cell size; empty for ColorBy::none.
VertexCurvatures vertex_curvatures_and_features_for(const Tape& tape, const MeshResult& meshed, ColorBy by,
                                                    int threads = 0);

// Its values alone.
HugePageVector<double> vertex_curvatures_for(const Tape& tape, const MeshResult& meshed, ColorBy by,
                                             int threads = 0);

}  // namespace imp
