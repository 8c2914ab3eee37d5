#pragma once
// Which tape each run of the mesh's vertices may be evaluated with
// (MeshResult::vertex_tapes): the tape simplified for the brick that made them.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "mesh/brick.hpp"
#include "mesh/mesher.hpp"
#include "mesh/prune.hpp"

namespace imp {

// The pieces' runs of vertex ids with their bricks' tapes, runs in a row with the same
// tape merged (their boxes lie in the node the tape was made for, and so does the box
// around them). `pieces` in merge order, with the weld's first_new; `bricks` in
// order, as find_surface_bricks yields them; `whole_tape` the mesher's.
std::vector<VertexTapeRun> vertex_tape_runs(std::span<const BrickPiece* const> pieces,
                                            std::span<const std::uint32_t> first_new, std::size_t vertex_count,
                                            std::span<const SurfaceBrick> bricks, const Grid& grid,
                                            const Tape& whole_tape);

}  // namespace imp
