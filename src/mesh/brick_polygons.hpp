#pragma once
// The surface's polygons in a brick's cells, with their vertices placed on the cell
// edges the surface crosses: what marching cubes triangulates and the dual mesher
// puts its vertices among. Each cell's case (case_table.hpp) gives its polygons; the
// brick's crossings are then refined onto the surface together, in float batches
// (refine.hpp). Crossings are keyed by their grid edge (edge_key), so bricks that
// share a face weld there.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "base/huge_pages.hpp"
#include "mesh/brick.hpp"
#include "mesh/mesh_field.hpp"
#include "mesh/refine.hpp"

namespace imp {

// How vertices are placed.
struct VertexPlacement {
    RootTolerance tolerance;   // how close to the surface vertices must come (world units)
    // Vertices keep at least this distance from the ends of their edge, so that no two
    // vertices coincide and no triangle collapses, even once written as floats.
    double margin = 0.0;
    // On a face with two diagonal inside corners, join them where the field is
    // negative at the face's centre, rather than always keeping them apart as the
    // lab's marching cubes does. Where a sharp edge grazes a face, the fixed rule
    // bridges the two outside corners across the solid, and no vertex can lie on both
    // of the surface's sheets.
    bool decide_faces = false;
};

// Reusable per-thread memory, so bricks do not allocate.
struct BrickPolygonScratch {
    std::array<std::vector<double>, 3> coordinates;   // the brick's grid planes per axis
    std::vector<std::uint8_t> inside;        // per grid point: 1 where the sample is < 0
    std::vector<std::int32_t> edge_vertex;   // per local grid edge: vertex index or -1 (all -1 between bricks)
    std::vector<std::uint32_t> edges;        // local edge slot of each vertex, in order
    std::vector<std::uint8_t> polygon_sizes;        // the cells' polygons, in order...
    std::vector<std::uint32_t> polygon_vertices;    // ...their vertices, concatenated...
    std::vector<std::uint8_t> polygon_edges;        // ...the cube edges they lie on...
    std::vector<std::uint32_t> polygon_cells;       // ...the local cell of each...
    std::vector<std::uint16_t> polygon_cases;       // ...and its cell's case id (case_table.hpp)
    std::vector<SharedVertex> shared;        // the piece's shared vertices, being found
    std::vector<EdgeCrossing> crossings;     // per vertex: its edge, inside end first
    std::vector<EdgeRoot> roots;             // per vertex: where the crossing was found
    std::vector<glm::dvec3> positions;       // per vertex, before rounding to float
    RootScratch refine;
    // Where this thread's pieces keep their arrays until the weld: huge pages, so that
    // the pieces of a whole mesh fault in a few at a time.
    HugePageArena pieces;
};

// A cell edge of a brick: its lower grid point a, its upper one b, its axis.
struct LocalEdge {
    std::int64_t a[3], b[3];
    int axis;
};

class BrickPolygons {
public:
    // `piece` receives the vertices (in the order of first use) and the shared ones.
    BrickPolygons(const Grid& grid, const BrickRange& range, std::span<const float> values, MeshField& field,
                  const VertexPlacement& placement, BrickPolygonScratch& scratch, BrickPiece& piece);

    bool has_sign_change() const;
    // Finds every cell's polygons. The edge-to-vertex table stays filled until
    // forget_edges, for vertex_on_edge.
    void extract();
    // Refines every crossing onto the surface and fills the piece's vertices and its
    // shared ones, with room for `more` vertices after them (the piece's arrays live in
    // an arena, where a vector that grows leaves its old storage behind).
    void place_vertices(std::size_t more = 0);
    void forget_edges();

    // Grid points along each axis, and the local index of a point (x fastest).
    std::int64_t points(int axis) const { return points_[axis]; }
    std::size_t point_index(std::int64_t i, std::int64_t j, std::int64_t k) const {
        return static_cast<std::size_t>(i + points_[0] * (j + points_[1] * k));
    }
    // The vertex on a local edge slot (point index * 3 + axis), or -1.
    std::int32_t vertex_on_edge(std::size_t slot) const { return scratch_.edge_vertex[slot]; }
    LocalEdge edge_of(std::uint32_t slot) const;
    float value_at(std::int64_t i, std::int64_t j, std::int64_t k) const { return values_[point_index(i, j, k)]; }
    glm::dvec3 global_point(std::int64_t i, std::int64_t j, std::int64_t k) const {
        const auto& c = scratch_.coordinates;
        return {c[0][i], c[1][j], c[2][k]};
    }

private:
    std::uint16_t decided_case(std::int64_t i, std::int64_t j, std::int64_t k, std::uint8_t bits) const;
    void emit_polygon(std::int64_t i, std::int64_t j, std::int64_t k, std::uint16_t case_id,
                      const std::vector<std::uint8_t>& polygon);
    std::uint32_t edge_vertex(std::int64_t i, std::int64_t j, std::int64_t k, int edge);
    BrickVertex finish_vertex(std::size_t v);

    const BrickRange& range_;
    std::span<const float> values_;
    MeshField& field_;
    const VertexPlacement& placement_;
    BrickPolygonScratch& scratch_;
    BrickPiece& piece_;
    std::array<std::int64_t, 3> points_;
};

}  // namespace imp
