#pragma once
// Which half-edge collapses simplify_mesh (simplify.hpp) may make, and which it tries
// first. Collapsing u into a neighbour v removes u and the two triangles on the edge;
// u's other triangles take v in its place. Nothing moves, so every vertex stays where
// the mesher put it, on the surface.
//
// A collapse must keep the mesh a closed 2-manifold of the same topology (the link
// condition: u and v share only the two neighbours across their edge, and those keep
// three triangles or more), turn no triangle over or into a sliver, keep the sharp
// features (corners stay, crease vertices slide only along their crease), and look
// able to stay within the tolerance (the sagitta its new edges' end normals predict).
// Whether it really does is for the field to say (collapse_samples.hpp). Of the
// collapses allowed, the one along the shortest edge goes first, so that the
// triangles grow evenly.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/collapse_samples.hpp"
#include "mesh/corner_table.hpp"

namespace imp {

inline constexpr std::uint32_t kNoVertex = UINT32_MAX;

// What a vertex is to the sharp features, from the dihedral angles of its edges: on
// none, on a crease (two feature edges), or a corner (one, three or more).
enum class VertexFeature : std::uint8_t { smooth, crease, corner };

// The mesh as the rules read it.
struct CollapseMesh {
    std::span<const glm::vec3> positions;
    std::span<const glm::vec3> normals;
    const CornerTable* table = nullptr;
    std::span<const VertexFeature> features;
    std::span<const std::array<std::uint32_t, 2>> crease_neighbours;   // for crease vertices
    double tolerance = 0.0;
    double cell = 0.0;
    // Where set, collapses stay inside one region: the target's closed fan must lie in
    // it, as the removed vertex's must (the caller's to check).
    std::span<const std::uint32_t> region_of;
    std::uint32_t region = 0;
    // Where set, the shading stays: a new triangle whose corners' normals part (it lies
    // along a crease, whose vertices' normals are their sides' mean) may reach no
    // farther across the crease (band_width) than the removed vertex's triangles did,
    // or than uniform cells' bands do, and none may have a corner of the features.
    bool keep_bands = false;
};

struct Collapse {
    std::uint32_t target = kNoVertex;   // the neighbour u goes into; none: u stays
    int j = -1;                         // its place in u's fan
    // How far u lies from the planes of the new triangles, at most: where the surface
    // is flat, how far the new triangles can stray from the old ones.
    double height = 0.0;
};

// The first allowed collapse of u, whose fan is `fan`, leaving out the targets in
// `excluded`.
Collapse find_collapse(std::uint32_t u, const Fan& fan, const CollapseMesh& mesh,
                       std::span<const std::uint32_t> excluded);

// The triangles collapsing u into fan.at[j] makes, each with the new edges to measure
// (each once), in u's region, appended to `out`.
void collapse_triangles(std::uint32_t u, const Fan& fan, int j, const CollapseMesh& mesh,
                        std::vector<MeasuredTriangle>& out);

// Triangles whose normals part by no more than this (radians) lie in one plane, for
// simplify_mesh's flat-only mode.
inline constexpr double kFlatAngle = 1e-3;

// How far triangle (a, b, c) reaches across the crease its corners' normals part at: 0
// where they agree (it shades as the plane it lies in), else the farthest of its other
// corners from the line of its first crease corner along that crease, and infinite
// where none of its corners is on a crease. A viewer interpolates the normals across
// that width: the band along an edge that shades as a bevel.
double band_width(std::uint32_t a, std::uint32_t b, std::uint32_t c, const CollapseMesh& mesh);

// What u is to the sharp features, from the dihedral angles of its edges, and whether
// its triangles lie in one plane or two (a crease between flat faces), to kFlatAngle.
struct VertexClass {
    VertexFeature feature = VertexFeature::corner;
    std::array<std::uint32_t, 2> crease_neighbours{kNoVertex, kNoVertex};   // for a crease
    bool planar = false;
};
VertexClass classify_vertex(std::uint32_t u, const CornerTable& table, std::span<const glm::vec3> positions);

}  // namespace imp
