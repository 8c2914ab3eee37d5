#include "mesh/collapse_rules.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "mesh/mesh.hpp"

namespace imp {

namespace {

// An edge whose triangles meet at more than 30 degrees is a feature: well past what a
// surface resolved by the cells bends from one triangle to the next, well short of the
// creases of CSG.
constexpr double kFeatureCos = 0.8660254037844387;
// A crease turning by more than 45 degrees at a vertex makes it a corner.
constexpr double kStraightCreaseCos = -0.7071067811865476;
// A new triangle may turn at most 60 degrees from the one it replaces, and at most 30
// from the surface normal at each of its smooth corners.
constexpr double kReplacedNormalCos = 0.5;
constexpr double kVertexNormalCos = 0.8660254037844387;
// triangle_quality: 1 for an equilateral triangle, 0.15 about a 10:1 sliver. A new triangle keeps this, or the quality of the one it replaces.
constexpr double kMinQuality = 0.15;
// Twice the smallest area a new triangle may have, in cell faces.
constexpr double kMinDoubleArea = 2e-6;
// A triangle whose normal is this unsure (twice its area over its longest edge squared)
// says nothing about the dihedral angles at its edges.
constexpr double kUnsureNormal = 1e-3;

glm::dvec3 at(std::span<const glm::vec3> positions, std::uint32_t v) { return glm::dvec3(positions[v]); }

// The band along a crease that uniform cells shade as a bevel: the vertices next to
// the crease's lie within about a cell and a half of it.
constexpr double kBandCells = 1.6;

bool normals_agree(const CollapseMesh& m, std::uint32_t a, std::uint32_t b) {
    return glm::dot(glm::dvec3(m.normals[a]), glm::dvec3(m.normals[b])) >= std::cos(kFlatAngle);
}

// Collapsing u into fan.at[j] = v: its fan's triangles i = j + 1 .. j - 2 become
// (v, at[i], at[i + 1]); the edges (v, at[i]) for i = j + 2 .. j - 2 are new.
bool collapse_allowed(std::uint32_t u, const Fan& fan, int j, const CollapseMesh& m, double& height) {
    const std::uint32_t v = fan.at[j];
    const int before = fan.previous(j), after = fan.next(j);
    // The two triangles on the edge go: their third corners keep three or more.
    if (m.table->valence(fan.at[before]) <= 3 || m.table->valence(fan.at[after]) <= 3) return false;
    const glm::dvec3 pu = at(m.positions, u), pv = at(m.positions, v);
    const bool v_smooth = m.features[v] == VertexFeature::smooth;
    const glm::dvec3 nv(m.normals[v]);
    const double cell2 = m.cell * m.cell;
    height = 0.0;
    // The widest band u's triangles make along a crease, or a band as wide as the
    // uniform cells make: the new ones may be as wide, no wider (next to a corner,
    // where no one crease says how wide, only as wide).
    double widest_band = kBandCells * m.cell;
    for (int i = 0; m.keep_bands && i < fan.size; ++i) {
        const double width = band_width(u, fan.at[i], fan.at[fan.next(i)], m);
        if (std::isfinite(width)) widest_band = std::max(widest_band, width);
    }
    for (int i = after; i != before; i = fan.next(i)) {
        const std::uint32_t a = fan.at[i], b = fan.at[fan.next(i)];
        const glm::dvec3 pa = at(m.positions, a), pb = at(m.positions, b);
        const glm::dvec3 cross = glm::cross(pa - pv, pb - pv);
        const double double_area = glm::length(cross);
        if (double_area < kMinDoubleArea * cell2) return false;
        const glm::dvec3 normal = cross / double_area;
        height = std::max(height, std::fabs(glm::dot(normal, pu - pv)));
        // Turned from the old triangle: the angle's cosine, squared, against the bound's.
        const glm::dvec3 old_cross = glm::cross(pa - pu, pb - pu);
        const double turn = glm::dot(normal, old_cross);
        if (turn < 0.0 || turn * turn < kReplacedNormalCos * kReplacedNormalCos * glm::dot(old_cross, old_cross))
            return false;
        if (v_smooth && glm::dot(normal, nv) < kVertexNormalCos) return false;
        for (const std::uint32_t w : {a, b}) {
            if (m.features[w] == VertexFeature::smooth &&
                glm::dot(normal, glm::dvec3(m.normals[w])) < kVertexNormalCos)
                return false;
        }
        if (m.keep_bands && !(band_width(v, a, b, m) <= widest_band * (1.0 + 1e-9))) return false;
        const double new_quality = triangle_quality(pv, pa, pb);
        if (new_quality < kMinQuality && new_quality < triangle_quality(pu, pa, pb)) return false;
        // Where both ends of the new edge (v, a) are smooth, the sagitta of the arc
        // their normals describe.
        if (i != after && v_smooth && m.features[a] == VertexFeature::smooth) {
            const double sagitta = std::fabs(glm::dot(pa - pv, nv - glm::dvec3(m.normals[a]))) / 8.0;
            if (sagitta > m.tolerance) return false;
        }
    }
    // The link condition: no new edge may be one v already has.
    Fan around_v;
    if (!m.table->fan(v, around_v)) return false;
    if (!m.region_of.empty()) {
        for (int i = 0; i < around_v.size; ++i)
            if (m.region_of[around_v.at[i]] != m.region) return false;
    }
    for (int i = fan.next(after); i != before; i = fan.next(i))
        if (around_v.find(fan.at[i]) >= 0) return false;
    return true;
}

}  // namespace

double band_width(std::uint32_t a, std::uint32_t b, std::uint32_t c, const CollapseMesh& m) {
    if (normals_agree(m, a, b) && normals_agree(m, a, c)) return 0.0;
    const std::array<std::uint32_t, 3> corners = {a, b, c};
    for (const std::uint32_t on : corners) {
        if (m.features[on] != VertexFeature::crease) continue;
        const std::array<std::uint32_t, 2>& ends = m.crease_neighbours[on];
        const glm::dvec3 along = glm::normalize(at(m.positions, ends[1]) - at(m.positions, ends[0]));
        double width = 0.0;
        for (const std::uint32_t x : corners) {
            // A corner of the mesh's features says nothing of how wide the band is.
            if (m.features[x] == VertexFeature::corner) return INFINITY;
            const glm::dvec3 d = at(m.positions, x) - at(m.positions, on);
            width = std::max(width, glm::length(d - glm::dot(d, along) * along));
        }
        return width;
    }
    return INFINITY;
}

VertexClass classify_vertex(std::uint32_t u, const CornerTable& table, std::span<const glm::vec3> positions) {
    VertexClass c;
    Fan fan;
    if (!table.fan(u, fan)) return c;
    // The fan's triangles' unit normals, or zero where too thin to tell.
    const glm::dvec3 pu = at(positions, u);
    std::array<glm::dvec3, Fan::kMax> normals;
    for (int i = 0; i < fan.size; ++i) {
        const glm::dvec3 a = at(positions, fan.at[i]) - pu, b = at(positions, fan.at[fan.next(i)]) - pu;
        const glm::dvec3 cross = glm::cross(a, b);
        const double longest = std::max({glm::dot(a, a), glm::dot(b, b), glm::dot(b - a, b - a)});
        const double length = glm::length(cross);
        normals[i] = length > kUnsureNormal * longest ? cross / length : glm::dvec3(0.0);
    }
    int features = 0;
    for (int i = 0; i < fan.size; ++i) {
        // Edge (u, at[i]) lies between triangles i - 1 and i.
        const glm::dvec3 n0 = normals[fan.previous(i)], n1 = normals[i];
        const bool sure = n0 != glm::dvec3(0.0) && n1 != glm::dvec3(0.0);
        if (sure && glm::dot(n0, n1) >= kFeatureCos) continue;
        if (features < 2) c.crease_neighbours[features] = fan.at[i];
        ++features;
    }
    if (features == 0) {
        c.feature = VertexFeature::smooth;
    } else if (features == 2) {
        const glm::dvec3 d0 = glm::normalize(at(positions, c.crease_neighbours[0]) - pu);
        const glm::dvec3 d1 = glm::normalize(at(positions, c.crease_neighbours[1]) - pu);
        if (glm::dot(d0, d1) <= kStraightCreaseCos) c.feature = VertexFeature::crease;
    }
    if (c.feature != VertexFeature::crease) c.crease_neighbours = {kNoVertex, kNoVertex};
    // The planes the triangles lie in, up to two.
    const double flat_cos = std::cos(kFlatAngle);
    std::array<glm::dvec3, 2> planes;
    int count = 0;
    c.planar = true;
    for (int i = 0; i < fan.size && c.planar; ++i) {
        int k = 0;
        while (k < count && glm::dot(planes[k], normals[i]) < flat_cos) ++k;
        if (k < count) continue;
        if (count == 2 || normals[i] == glm::dvec3(0.0)) c.planar = false;
        else planes[count++] = normals[i];
    }
    return c;
}

Collapse find_collapse(std::uint32_t u, const Fan& fan, const CollapseMesh& m,
                       std::span<const std::uint32_t> excluded) {
    const VertexFeature feature = m.features[u];
    if (feature == VertexFeature::corner) return {};
    // The targets the features allow, by the length of their edge.
    struct Option {
        double length2;
        int j;
    };
    std::array<Option, Fan::kMax> options;   // uninitialised: only the first count are used
    int count = 0;
    const glm::dvec3 pu = at(m.positions, u);
    for (int j = 0; j < fan.size; ++j) {
        const std::uint32_t v = fan.at[j];
        if (feature == VertexFeature::crease && v != m.crease_neighbours[u][0] && v != m.crease_neighbours[u][1])
            continue;
        if (std::find(excluded.begin(), excluded.end(), v) != excluded.end()) continue;
        const glm::dvec3 d = at(m.positions, v) - pu;
        options[count++] = {glm::dot(d, d), j};
    }
    std::sort(options.begin(), options.begin() + count, [](const Option& a, const Option& b) {
        return a.length2 < b.length2 || (a.length2 == b.length2 && a.j < b.j);
    });
    for (int k = 0; k < count; ++k) {
        const int j = options[k].j;
        double height = 0.0;
        if (collapse_allowed(u, fan, j, m, height)) return {fan.at[j], j, height};
    }
    return {};
}

void collapse_triangles(std::uint32_t u, const Fan& fan, int j, const CollapseMesh& m,
                        std::vector<MeasuredTriangle>& out) {
    const std::uint32_t v = fan.at[j];
    const int before = fan.previous(j), after = fan.next(j);
    auto sharp = [&](std::uint32_t w) { return m.features[w] != VertexFeature::smooth; };
    for (int i = after; i != before; i = fan.next(i)) {
        const std::uint32_t a = fan.at[i], b = fan.at[fan.next(i)];
        // The edge (v, a) is new but for the first triangle; the next triangle
        // measures (b, v).
        const std::uint8_t edges = i == after ? 0 : 1;
        out.push_back({{v, a, b}, edges, u, true, sharp(v) || sharp(a) || sharp(b)});
    }
}

}  // namespace imp
