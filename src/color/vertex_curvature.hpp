#pragma once
// Curvature at mesh vertices, for colouring and for the values a file stores: double
// jets evaluated in batches on all cores (on the tapes the mesher simplified for each
// region, where given), turned into curvatures by the query library's formulas. Each
// value is the point query's at the vertex's stored position; float jets are not
// enough, as curvature divides second derivatives that cancel near faces and blends.

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "color/color_by.hpp"
#include "base/huge_pages.hpp"
#include "mesh/mesher.hpp"
#include "query/curvature.hpp"
#include "tape/tape.hpp"

namespace imp {

// Entry i is the chosen curvature at points[i], NaN where it is undefined there (the
// gradient vanishes or is not finite, or there are no second derivatives). `threads`
// as MeshOptions::threads (0: all cores). A value per vertex of a fine mesh is MBs,
// written once: in huge pages.
HugePageVector<double> vertex_curvatures(const Tape& tape, std::span<const glm::vec3> points,
                                      CurvatureKind kind, int threads = 0);

// The same, each run of points through its own tape (MeshResult::vertex_tapes for the
// mesh's positions): the points of a run that lie in its box take its tape, which
// there equals `tape`; the few outside (rounded to float past the box) take `tape`.
HugePageVector<double> vertex_curvatures(const Tape& tape, std::span<const glm::vec3> points,
                                         std::span<const VertexTapeRun> runs, CurvatureKind kind,
                                         int threads = 0);

// What --color asks for at each vertex of a mesh, on the tapes the mesher simplified
// for each region; empty for ColorBy::none.
HugePageVector<double> vertex_curvatures_for(const Tape& tape, const MeshResult& meshed, ColorBy by,
                                             int threads = 0);

}  // namespace imp
