#pragma once
// Marching cubes over a brick's cells: each cell's case (case_table.hpp) gives its
// polygons, whose vertices lie on the cell edges the surface crosses. The brick's
// vertices are then refined onto the surface together, in float batches (refine.hpp),
// and the polygons triangulated. Vertices are keyed by their grid edge (edge_key), so
// bricks that share a face weld there.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "mesh/extract.hpp"
#include "base/huge_pages.hpp"
#include "mesh/refine.hpp"

namespace imp {

// How vertices are placed.
struct VertexPlacement {
    RootTolerance tolerance;   // how close to the surface vertices must come (world units)
    // Vertices keep at least this distance from the ends of their edge, so that no two
    // vertices coincide and no triangle collapses, even once written as floats.
    double margin = 0.0;
};

// Reusable per-thread memory, so bricks do not allocate.
struct MarchingCubesScratch {
    std::array<std::vector<double>, 3> coordinates;   // the brick's grid planes per axis
    std::vector<std::uint8_t> inside;        // per grid point: 1 where the sample is < 0
    std::vector<std::int32_t> edge_vertex;   // per local grid edge: vertex index or -1 (all -1 between bricks)
    std::vector<std::uint32_t> edges;        // local edge slot of each vertex, in order
    std::vector<std::uint8_t> polygon_sizes;        // the cells' polygons, in order...
    std::vector<std::uint32_t> polygon_vertices;    // ...their vertices, concatenated...
    std::vector<std::uint8_t> polygon_edges;        // ...and the cube edges they lie on
    std::vector<std::uint32_t> triangles;    // the piece's triangles, being built
    std::vector<SharedVertex> shared;        // the piece's shared vertices, being found
    std::vector<EdgeCrossing> crossings;     // per vertex: its edge, inside end first
    std::vector<EdgeRoot> roots;             // per vertex: where the crossing was found
    RootScratch refine;
    // Where this thread's pieces keep their arrays until the weld: huge pages, so that
    // the pieces of a whole mesh fault in a few at a time.
    HugePageArena pieces;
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
