#include "self_intersection.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <gmpxx.h>

namespace imp::test {
namespace {

// The unit roundoff of double: every operation on doubles in the filters below is
// within a relative 2^-53 of the exact result (no operand or result of theirs can be
// subnormal: float coordinates differ by at least 2^-149, and three such factors
// stay far above the smallest normal double).
constexpr double kUnit = 0x1p-53;

// Scaled by 2^-e, with e the smallest of these exponents, each float is an integer:
// a float is m 2^(x - 24) with frexp's exponent x and an integer |m| < 2^24.
template <std::size_t N>
std::array<mpz_class, N> as_integers(const std::array<float, N>& values) {
    int lowest = INT_MAX;
    for (float v : values) {
        if (v == 0.0f) continue;
        int exponent = 0;
        std::frexp(v, &exponent);
        lowest = std::min(lowest, exponent - 24);
    }
    if (lowest == INT_MAX) lowest = 0;
    std::array<mpz_class, N> out;
    for (std::size_t i = 0; i < N; ++i) out[i] = mpz_class(std::ldexp(double(values[i]), -lowest));
    return out;
}

int exact_orientation(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    const auto v = as_integers<12>({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z});
    const mpz_class bx = v[3] - v[0], by = v[4] - v[1], bz = v[5] - v[2];
    const mpz_class cx = v[6] - v[0], cy = v[7] - v[1], cz = v[8] - v[2];
    const mpz_class dx = v[9] - v[0], dy = v[10] - v[1], dz = v[11] - v[2];
    return sgn(bx * (cy * dz - cz * dy) + by * (cz * dx - cx * dz) + bz * (cx * dy - cy * dx));
}

int exact_orientation_2d(glm::vec2 a, glm::vec2 b, glm::vec2 c) {
    const auto v = as_integers<6>({a.x, a.y, b.x, b.y, c.x, c.y});
    return sgn((v[0] - v[4]) * (v[3] - v[5]) - (v[1] - v[5]) * (v[2] - v[4]));
}

// The sign of det[a - c, b - c]: +1 when a, b, c turn counter-clockwise.
int orientation_2d(glm::vec2 a, glm::vec2 b, glm::vec2 c) {
    const double acx = double(a.x) - c.x, acy = double(a.y) - c.y;
    const double bcx = double(b.x) - c.x, bcy = double(b.y) - c.y;
    const double left = acx * bcy, right = acy * bcx;
    const double det = left - right;
    // Each product carries at most four roundings (two differences, its own, the final
    // subtraction), so det is within gamma_4 (about 4u) of the sum S of the exact
    // products' magnitudes; the permanent, made of the same rounded factors, is at
    // least (1 - gamma_4) S. Twice that bound leaves room to spare.
    const double permanent = std::fabs(left) + std::fabs(right);
    const double bound = 8.0 * kUnit * permanent;
    if (det > bound) return 1;
    if (det < -bound) return -1;
    if (permanent == 0.0) return 0;  // every product has an exactly zero factor
    return exact_orientation_2d(a, b, c);
}

// The coordinates left when `axis` is dropped.
glm::vec2 project(glm::vec3 p, int axis) {
    return axis == 0 ? glm::vec2(p.y, p.z) : axis == 1 ? glm::vec2(p.z, p.x) : glm::vec2(p.x, p.y);
}

bool mixed(int a, int b, int c) { return (a > 0 || b > 0 || c > 0) && (a < 0 || b < 0 || c < 0); }

using Corners = std::array<glm::vec3, 3>;

// An axis along which the triangle projects to a triangle of nonzero area; -1 when it
// has none, its corners being collinear. Dropping that axis maps the triangle's plane
// one to one onto the other two, so incidences in the plane survive the projection.
int flat_axis(const Corners& t) {
    for (int axis = 0; axis < 3; ++axis)
        if (orientation_2d(project(t[0], axis), project(t[1], axis), project(t[2], axis)) != 0) return axis;
    return -1;
}

// p, collinear with a and b, lies between them.
bool between(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
           p.y <= std::max(a.y, b.y);
}

// Closed segments pq and rs share a point.
bool segments_meet(glm::vec2 p, glm::vec2 q, glm::vec2 r, glm::vec2 s) {
    const int p_side = orientation_2d(r, s, p), q_side = orientation_2d(r, s, q);
    const int r_side = orientation_2d(p, q, r), s_side = orientation_2d(p, q, s);
    if (p_side * q_side < 0 && r_side * s_side < 0) return true;
    return (p_side == 0 && between(p, r, s)) || (q_side == 0 && between(q, r, s)) ||
           (r_side == 0 && between(r, p, q)) || (s_side == 0 && between(s, p, q));
}

bool point_in_triangle(glm::vec2 p, const std::array<glm::vec2, 3>& t) {
    return !mixed(orientation_2d(t[0], t[1], p), orientation_2d(t[1], t[2], p), orientation_2d(t[2], t[0], p));
}

std::array<glm::vec2, 3> project(const Corners& t, int axis) {
    return {project(t[0], axis), project(t[1], axis), project(t[2], axis)};
}

// Closed segment pq meets closed triangle t, all in one plane.
bool segment_meets_triangle(glm::vec2 p, glm::vec2 q, const std::array<glm::vec2, 3>& t) {
    if (point_in_triangle(p, t)) return true;  // else pq meets t only across a side
    for (int e = 0; e < 3; ++e)
        if (segments_meet(p, q, t[e], t[(e + 1) % 3])) return true;
    return false;
}

// Closed segment pq meets closed triangle t; p_side and q_side are the orientations of
// p and q against t's plane, and axis is flat_axis(t).
bool segment_meets_triangle(glm::vec3 p, glm::vec3 q, int p_side, int q_side, const Corners& t, int axis) {
    if (p_side * q_side > 0) return false;
    if (p_side == 0 && q_side == 0) return segment_meets_triangle(project(p, axis), project(q, axis), project(t, axis));
    // pq crosses the plane at one point: it lies in t unless the line pq passes two of
    // t's edges on opposite sides.
    return !mixed(orientation(p, q, t[0], t[1]), orientation(p, q, t[1], t[2]), orientation(p, q, t[2], t[0]));
}

struct Triangle {
    std::array<std::uint32_t, 3> v;
    Corners p;
    int axis;  // flat_axis(p)
};

std::array<int, 3> sides(const Triangle& plane, const Corners& points) {
    std::array<int, 3> s;
    for (int i = 0; i < 3; ++i) s[i] = orientation(plane.p[0], plane.p[1], plane.p[2], points[i]);
    return s;
}

bool one_strict_side(const std::array<int, 3>& s) {
    return (s[0] > 0 && s[1] > 0 && s[2] > 0) || (s[0] < 0 && s[1] < 0 && s[2] < 0);
}

bool triangles_meet(const Triangle& a, const Triangle& b) {
    const std::array<int, 3> b_sides = sides(a, b.p);
    if (one_strict_side(b_sides)) return false;
    if (b_sides == std::array<int, 3>{0, 0, 0}) {
        const auto a2 = project(a.p, a.axis), b2 = project(b.p, a.axis);
        for (int e = 0; e < 3; ++e)
            if (segment_meets_triangle(a2[e], a2[(e + 1) % 3], b2)) return true;
        return point_in_triangle(b2[0], a2);  // b inside a
    }
    const std::array<int, 3> a_sides = sides(b, a.p);
    if (one_strict_side(a_sides)) return false;
    for (int e = 0; e < 3; ++e) {
        const int f = (e + 1) % 3;
        if (segment_meets_triangle(a.p[e], a.p[f], a_sides[e], a_sides[f], b.p, b.axis)) return true;
        if (segment_meets_triangle(b.p[e], b.p[f], b_sides[e], b_sides[f], a.p, a.axis)) return true;
    }
    return false;
}

int corner_of(const Triangle& t, std::uint32_t vertex) {
    for (int i = 0; i < 3; ++i)
        if (t.v[i] == vertex) return i;
    return -1;
}

// Triangles sharing the corner at a.p[i] and b.p[j]: they meet elsewhere exactly when
// the side of one facing the shared corner meets the other (near the corner each is
// the cone of its two edges there, and a ray in both cones leaves the shorter of the
// two triangles through that side).
bool meet_beyond_corner(const Triangle& a, int i, const Triangle& b, int j) {
    auto far_side_meets = [](const Triangle& s, int corner, const Triangle& t) {
        const glm::vec3 p = s.p[(corner + 1) % 3], q = s.p[(corner + 2) % 3];
        return segment_meets_triangle(p, q, orientation(t.p[0], t.p[1], t.p[2], p),
                                      orientation(t.p[0], t.p[1], t.p[2], q), t.p, t.axis);
    };
    return far_side_meets(a, i, b) || far_side_meets(b, j, a);
}

// Triangles sharing the edge from a.p[i] to the next corner, with the corners a.p[k]
// and b.p[l] off it: apart from their planes' common line they meet only when coplanar
// with the two off corners on one side of the edge.
bool overlap_beyond_edge(const Triangle& a, int i, int k, const Triangle& b, int l) {
    const glm::vec3 u = a.p[i], w = a.p[(i + 1) % 3];
    if (orientation(u, w, a.p[k], b.p[l]) != 0) return false;
    const glm::vec2 u2 = project(u, a.axis), w2 = project(w, a.axis);
    return orientation_2d(u2, w2, project(a.p[k], a.axis)) == orientation_2d(u2, w2, project(b.p[l], a.axis));
}

bool improper(const Triangle& a, const Triangle& b) {
    std::array<int, 3> in_b{};
    int shared = 0;
    for (int i = 0; i < 3; ++i) {
        in_b[i] = corner_of(b, a.v[i]);
        shared += in_b[i] >= 0;
    }
    if (shared == 0) return triangles_meet(a, b);
    if (shared == 3) return true;
    if (shared == 1) {
        const int i = int(std::find_if(in_b.begin(), in_b.end(), [](int j) { return j >= 0; }) - in_b.begin());
        return meet_beyond_corner(a, i, b, in_b[i]);
    }
    const int k = int(std::find(in_b.begin(), in_b.end(), -1) - in_b.begin());  // a's corner off the edge
    const int l = 3 - in_b[(k + 1) % 3] - in_b[(k + 2) % 3];                     // b's
    return overlap_beyond_edge(a, (k + 1) % 3, k, b, l);
}

// A uniform grid of cells about the size of an average triangle's box, each listing
// the triangles whose boxes reach into it. A pair of triangles is looked at in one
// cell only: the one holding the low corner of their boxes' overlap. It suits meshes
// whose triangles are alike in size and spread over their box, as a mesher's are; a
// few triangles far off or far larger crowd the rest into few cells, and it slows.
class Grid {
public:
    Grid(const std::vector<glm::vec3>& lo, const std::vector<glm::vec3>& hi) {
        glm::vec3 min = lo[0], max = hi[0];
        double mean_extent = 0.0;
        for (std::size_t t = 0; t < lo.size(); ++t) {
            min = glm::min(min, lo[t]);
            max = glm::max(max, hi[t]);
            const glm::vec3 e = hi[t] - lo[t];
            mean_extent += std::max({e.x, e.y, e.z});
        }
        mean_extent /= double(lo.size());
        origin_ = glm::dvec3(min);
        const glm::dvec3 extent = glm::dvec3(max) - origin_;
        // Enough cells for a few per triangle, and no more, however the mesh is spread.
        const double most_cells = 8.0 * double(lo.size()) + 64.0;
        double cell = mean_extent;
        const double cells = (extent.x / cell + 1.0) * (extent.y / cell + 1.0) * (extent.z / cell + 1.0);
        if (cells > most_cells) cell *= std::cbrt(cells / most_cells);
        inv_cell_ = 1.0 / cell;
        for (int k = 0; k < 3; ++k) dims_[k] = int(extent[k] * inv_cell_) + 1;

        first_.assign(cell_count() + 1, 0);
        for_each_cell(lo, hi, [&](std::size_t c, std::uint32_t) { ++first_[c + 1]; });
        for (std::size_t c = 0; c < cell_count(); ++c) first_[c + 1] += first_[c];
        items_.resize(first_.back());
        std::vector<std::size_t> fill(first_.begin(), first_.end() - 1);
        for_each_cell(lo, hi, [&](std::size_t c, std::uint32_t t) { items_[fill[c]++] = t; });
        low_cell_.reserve(lo.size());
        for (const glm::vec3& p : lo) low_cell_.push_back(cell_of(p));
    }

    std::size_t cell_count() const { return std::size_t(dims_.x) * dims_.y * dims_.z; }

    // Calls visit(t, u) for each pair of triangles listed together, once per pair.
    template <class Visit>
    void for_each_pair(Visit&& visit) const {
        for (std::size_t c = 0; c < cell_count(); ++c) {
            for (std::size_t i = first_[c]; i < first_[c + 1]; ++i) {
                for (std::size_t j = i + 1; j < first_[c + 1]; ++j) {
                    const std::uint32_t t = items_[i], u = items_[j];
                    if (linear(glm::max(low_cell_[t], low_cell_[u])) != c) continue;
                    if (!visit(t, u)) return;
                }
            }
        }
    }

private:
    // Monotonic in each coordinate, so a point inside a box falls in a cell the box reaches.
    glm::ivec3 cell_of(glm::vec3 p) const {
        glm::ivec3 c;
        for (int k = 0; k < 3; ++k)
            c[k] = std::clamp(int(std::floor((double(p[k]) - origin_[k]) * inv_cell_)), 0, dims_[k] - 1);
        return c;
    }

    std::size_t linear(glm::ivec3 c) const {
        return std::size_t(c.x) + std::size_t(dims_.x) * (std::size_t(c.y) + std::size_t(dims_.y) * std::size_t(c.z));
    }

    template <class Add>
    void for_each_cell(const std::vector<glm::vec3>& lo, const std::vector<glm::vec3>& hi, Add&& add) const {
        for (std::size_t t = 0; t < lo.size(); ++t) {
            const glm::ivec3 a = cell_of(lo[t]), b = cell_of(hi[t]);
            for (int z = a.z; z <= b.z; ++z)
                for (int y = a.y; y <= b.y; ++y)
                    for (int x = a.x; x <= b.x; ++x) add(linear({x, y, z}), std::uint32_t(t));
        }
    }

    glm::dvec3 origin_;
    double inv_cell_ = 1.0;
    glm::ivec3 dims_{1};
    std::vector<std::size_t> first_;
    std::vector<std::uint32_t> items_;
    std::vector<glm::ivec3> low_cell_;
};

bool boxes_touch(glm::vec3 lo_a, glm::vec3 hi_a, glm::vec3 lo_b, glm::vec3 hi_b) {
    return glm::all(glm::lessThanEqual(lo_a, hi_b)) && glm::all(glm::lessThanEqual(lo_b, hi_a));
}

}  // namespace

int orientation(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    const double bx = double(b.x) - a.x, by = double(b.y) - a.y, bz = double(b.z) - a.z;
    const double cx = double(c.x) - a.x, cy = double(c.y) - a.y, cz = double(c.z) - a.z;
    const double dx = double(d.x) - a.x, dy = double(d.y) - a.y, dz = double(d.z) - a.z;
    const double x1 = cy * dz, x2 = cz * dy;
    const double y1 = cz * dx, y2 = cx * dz;
    const double z1 = cx * dy, z2 = cy * dx;
    const double det = bx * (x1 - x2) + by * (y1 - y2) + bz * (z1 - z2);
    // Each of the six products of three differences carries at most eight roundings
    // (three differences, two products, one difference, two sums), so det is within
    // gamma_8 (about 8u) of the sum S of the exact products' magnitudes; the permanent,
    // made of the same rounded factors, is at least (1 - gamma_9) S. Twice that bound
    // leaves room to spare.
    const double permanent = std::fabs(bx) * (std::fabs(x1) + std::fabs(x2)) +
                             std::fabs(by) * (std::fabs(y1) + std::fabs(y2)) +
                             std::fabs(bz) * (std::fabs(z1) + std::fabs(z2));
    const double bound = 16.0 * kUnit * permanent;
    if (det > bound) return 1;
    if (det < -bound) return -1;
    if (permanent == 0.0) return 0;  // every product has an exactly zero factor
    return exact_orientation(a, b, c, d);
}

std::vector<std::pair<std::size_t, std::size_t>> self_intersections(const Mesh& mesh, std::size_t limit) {
    if (mesh.indices.size() % 3 != 0)
        throw std::invalid_argument("self_intersections: " + std::to_string(mesh.indices.size()) +
                                    " indices, not a multiple of 3");
    std::vector<std::pair<std::size_t, std::size_t>> found;
    std::vector<Triangle> live;
    std::vector<std::size_t> live_index;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        Triangle tri;
        for (int i = 0; i < 3; ++i) {
            tri.v[i] = mesh.indices[3 * t + i];
            if (tri.v[i] >= mesh.positions.size())
                throw std::invalid_argument("self_intersections: triangle " + std::to_string(t) + " uses vertex " +
                                            std::to_string(tri.v[i]) + " of " +
                                            std::to_string(mesh.positions.size()));
            tri.p[i] = mesh.positions[tri.v[i]];
            if (!std::isfinite(tri.p[i].x) || !std::isfinite(tri.p[i].y) || !std::isfinite(tri.p[i].z))
                throw std::invalid_argument("self_intersections: triangle " + std::to_string(t) + " has vertex " +
                                            std::to_string(tri.v[i]) + " at a position not finite");
        }
        tri.axis = flat_axis(tri.p);
        if (tri.axis < 0) {
            if (found.size() < limit) found.emplace_back(t, t);
            continue;
        }
        live.push_back(tri);
        live_index.push_back(t);
    }
    if (live.empty() || found.size() >= limit) return found;

    std::vector<glm::vec3> lo, hi;
    lo.reserve(live.size());
    hi.reserve(live.size());
    for (const Triangle& t : live) {
        lo.push_back(glm::min(glm::min(t.p[0], t.p[1]), t.p[2]));
        hi.push_back(glm::max(glm::max(t.p[0], t.p[1]), t.p[2]));
    }
    Grid(lo, hi).for_each_pair([&](std::uint32_t t, std::uint32_t u) {
        if (boxes_touch(lo[t], hi[t], lo[u], hi[u]) && improper(live[t], live[u]))
            found.emplace_back(std::min(live_index[t], live_index[u]), std::max(live_index[t], live_index[u]));
        return found.size() < limit;
    });
    std::sort(found.begin(), found.end());
    return found;
}

}  // namespace imp::test
