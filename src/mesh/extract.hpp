#pragma once
// The surface inside one brick, from the brick's grid values: the seam between the
// bricks' bookkeeping (prune.hpp, schedule.hpp, brick_values.hpp) and the method that
// makes triangles: marching cubes (marching_cubes.hpp) or dual contouring
// (dual_contouring.hpp).
//
// A piece names each vertex that other bricks may also make by a key they all agree
// on, and says whether this brick owns it (is the first in merge order to have it), so
// that the pieces weld into one mesh (weld.hpp). A method that needs values beyond the
// brick's own grid points evaluates them with the field it is given.

#include <span>

#include "mesh/brick.hpp"
#include "mesh/mesh_field.hpp"

namespace imp {

class Extractor {
public:
    virtual ~Extractor() = default;
    // `values`: the samples of all the brick's (cells + 1)^3 grid points, x fastest.
    // `field`: the field near the brick, for placing vertices. Called from several
    // threads at once, for different bricks. The piece's arrays may live in memory
    // the extractor keeps: it must outlive the weld of its pieces.
    virtual BrickPiece extract(const BrickRange& range, std::span<const float> values, MeshField& field) = 0;
};

}  // namespace imp
