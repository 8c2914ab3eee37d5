#pragma once
// Marching cubes over a brick's cells: the cells' polygons (brick_polygons.hpp),
// triangulated.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "mesh/brick_polygons.hpp"
#include "mesh/extract.hpp"

namespace imp {

// Reusable per-thread memory, so bricks do not allocate.
struct MarchingCubesScratch {
    BrickPolygonScratch polygons;
    std::vector<std::uint32_t> triangles;    // the piece's triangles, being built
};

class MarchingCubes final : public Extractor {
public:
    MarchingCubes(const Grid& grid, const VertexPlacement& placement);
    BrickPiece extract(const BrickRange& range, std::span<const float> values, MeshField& field) override;

private:
    const Grid& grid_;
    VertexPlacement placement_;
    tbb::enumerable_thread_specific<MarchingCubesScratch> scratch_;
};

}  // namespace imp
