#pragma once
// The work of `imp mesh` once the script has run: choose the box, mesh the shape,
// colour it by curvature, add the requested extras and write the file atomically.
// The REPL's `:mesh` calls the same function.

#include <iosfwd>
#include <string>

#include "app/mesh_request.hpp"
#include "export/encoders.hpp"
#include "field/shape.hpp"
#include "tape/tape.hpp"

namespace imp {

// Meshes `shape` and writes request.output. Errors are printed to `err` as
// "imp: error: ..." and give a non-zero exit code; `out` receives --stats.
// `parse_seconds` is the time the caller spent reading and running the script.
// With `glb`, the scene is encoded into it as glTF binary instead (imp view).
int run_mesh_job(const Shape& shape, const MeshRequest& request, std::ostream& out,
                 std::ostream& err, double parse_seconds = 0.0, EncodedBytes* glb = nullptr);

// The box to mesh and its cell size: --bounds, then the shape's bounded() box, then
// its field bounds (from `tape`, the shape's compiled) padded by two cells. Throws
// std::invalid_argument for an unbounded or empty shape, naming the open axes.
struct MeshBox {
    Bounds box;
    double cell = 0.0;
};
MeshBox choose_mesh_box(const Shape& shape, const Tape& tape, const MeshRequest& request);

// How far the dual mesh may stray where its cells merge, without --tolerance.
inline constexpr double kDefaultToleranceCells = 0.05;
// --tolerance, or its default for a grid of this cell size.
inline double mesh_tolerance(const MeshRequest& request, double cell) {
    return request.tolerance ? *request.tolerance : kDefaultToleranceCells * cell;
}

}  // namespace imp
