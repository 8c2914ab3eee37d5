#include "mesh/triangle_contact.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include <gmpxx.h>

namespace imp {

namespace {

// The unit roundoff of double: every operation on doubles in the filters below is
// within a relative 2^-53 of the exact result (no operand or result of theirs can be
// subnormal: float coordinates differ by at least 2^-149, and three such factors
// stay far above the smallest normal double).
constexpr double kUnit = 0x1p-53;

// 128-bit integers: where the floats' exponents lie close together, as those of nearby
// mesh vertices do, the exact determinants fit, and cost no allocation.
__extension__ using Int128 = __int128;

// Scaled by 2^-e, with e the smallest of these exponents, each float is an integer:
// a float is m 2^(x - 24) with frexp's exponent x and an integer |m| < 2^24. `bits`
// is how many bits the largest then takes.
template <std::size_t N>
int integer_exponent(const std::array<float, N>& values, int& bits) {
    int lowest = INT_MAX, highest = INT_MIN;
    for (float v : values) {
        if (v == 0.0f) continue;
        int exponent = 0;
        std::frexp(v, &exponent);
        lowest = std::min(lowest, exponent - 24);
        highest = std::max(highest, exponent);
    }
    if (lowest == INT_MAX) return bits = 0;
    bits = highest - lowest;
    return lowest;
}

template <class Integer, std::size_t N>
std::array<Integer, N> as_integers(const std::array<float, N>& values, int lowest) {
    std::array<Integer, N> out;
    for (std::size_t i = 0; i < N; ++i) {
        if constexpr (std::is_same_v<Integer, Int128>)
            out[i] = Int128(std::int64_t(std::ldexp(double(values[i]), -lowest)));
        else
            out[i] = mpz_class(std::ldexp(double(values[i]), -lowest));
    }
    return out;
}

int sign_of(Int128 x) { return x > 0 ? 1 : x < 0 ? -1 : 0; }
int sign_of(const mpz_class& x) { return sgn(x); }

template <class Integer>
int integer_orientation(const std::array<float, 12>& f, int lowest) {
    const auto v = as_integers<Integer>(f, lowest);
    const Integer bx = v[3] - v[0], by = v[4] - v[1], bz = v[5] - v[2];
    const Integer cx = v[6] - v[0], cy = v[7] - v[1], cz = v[8] - v[2];
    const Integer dx = v[9] - v[0], dy = v[10] - v[1], dz = v[11] - v[2];
    return sign_of(Integer(bx * (cy * dz - cz * dy) + by * (cz * dx - cx * dz) + bz * (cx * dy - cy * dx)));
}

template <class Integer>
int integer_orientation_2d(const std::array<float, 6>& f, int lowest) {
    const auto v = as_integers<Integer>(f, lowest);
    return sign_of(Integer((v[0] - v[4]) * (v[3] - v[5]) - (v[1] - v[5]) * (v[2] - v[4])));
}

// Integers of up to 40 bits: differences of 41, and three products of three summed
// stay under 2^126. In two dimensions, up to 61 bits.
int exact_orientation(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    const std::array<float, 12> f{a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z};
    int bits = 0;
    const int lowest = integer_exponent(f, bits);
    return bits <= 40 ? integer_orientation<Int128>(f, lowest) : integer_orientation<mpz_class>(f, lowest);
}

int exact_orientation_2d(glm::vec2 a, glm::vec2 b, glm::vec2 c) {
    const std::array<float, 6> f{a.x, a.y, b.x, b.y, c.x, c.y};
    int bits = 0;
    const int lowest = integer_exponent(f, bits);
    return bits <= 61 ? integer_orientation_2d<Int128>(f, lowest) : integer_orientation_2d<mpz_class>(f, lowest);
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

// An axis along which the triangle projects to a triangle of nonzero area, the one its
// normal leans most along where it can; -1 when it has none, its corners being
// collinear. Dropping that axis maps the triangle's plane one to one onto the other
// two, so incidences in the plane survive the projection.
int flat_axis(const Corners& t) {
    const glm::dvec3 u = glm::dvec3(t[1]) - glm::dvec3(t[0]), w = glm::dvec3(t[2]) - glm::dvec3(t[0]);
    const glm::dvec3 n = glm::abs(glm::cross(u, w));
    const int leaning = n.x >= n.y && n.x >= n.z ? 0 : n.y >= n.z ? 1 : 2;
    // Far above what rounding could make of a zero, that area is surely not zero.
    const double scale = (std::fabs(u.x) + std::fabs(u.y) + std::fabs(u.z)) * (std::fabs(w.x) + std::fabs(w.y) + std::fabs(w.z));
    if (n[leaning] > 1e-12 * scale) return leaning;
    for (int k = 0; k < 3; ++k) {
        const int axis = (leaning + k) % 3;
        if (orientation_2d(project(t[0], axis), project(t[1], axis), project(t[2], axis)) != 0) return axis;
    }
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

std::array<int, 3> sides(const ContactTriangle& plane, const Corners& points) {
    std::array<int, 3> s;
    for (int i = 0; i < 3; ++i) s[i] = orientation(plane.p[0], plane.p[1], plane.p[2], points[i]);
    return s;
}

bool one_strict_side(const std::array<int, 3>& s) {
    return (s[0] > 0 && s[1] > 0 && s[2] > 0) || (s[0] < 0 && s[1] < 0 && s[2] < 0);
}

// Seen along a's axis, one edge of a triangle has the other on its far side, all but
// a vertex they share, which may lie on the edge's line. They then meet at that vertex
// at most (each non-degenerate view holds one point of its triangle's plane over each
// point). Flat neighbours, which the tests in space could tell apart only exactly,
// are told apart so.
bool apart_seen_along(const ContactTriangle& a, const ContactTriangle& b) {
    const int axis = a.axis;
    auto separates = [axis](const ContactTriangle& s, const ContactTriangle& t) {
        for (int e = 0; e < 3; ++e) {
            const int f = (e + 1) % 3, g = (e + 2) % 3;
            const glm::vec2 p = project(s.p[e], axis), q = project(s.p[f], axis);
            const int own = orientation_2d(p, q, project(s.p[g], axis));
            if (own == 0) continue;
            bool beyond = true;
            for (int c = 0; c < 3 && beyond; ++c) {
                if (t.v[c] == s.v[e] || t.v[c] == s.v[f]) continue;
                beyond = orientation_2d(p, q, project(t.p[c], axis)) == -own;
            }
            if (beyond) return true;
        }
        return false;
    };
    return separates(a, b) || separates(b, a);
}

// The corners of t that s lacks lie on one side of s's plane, by far more than
// rounding could move them: t then meets s at most where they share corners (off the
// plane but for a shared vertex, t meets it only there; off it but for a shared edge,
// they are not coplanar). Most pairs in a mesh are told apart so, in double, before
// any of the exact predicates.
bool surely_off_plane(const ContactTriangle& s, const ContactTriangle& t) {
    const glm::dvec3 origin(s.p[0]);
    const glm::dvec3 n = glm::cross(glm::dvec3(s.p[1]) - origin, glm::dvec3(s.p[2]) - origin);
    const double n1 = std::fabs(n.x) + std::fabs(n.y) + std::fabs(n.z);
    int side = 0;
    for (int c = 0; c < 3; ++c) {
        if (t.v[c] == s.v[0] || t.v[c] == s.v[1] || t.v[c] == s.v[2]) continue;
        const glm::dvec3 q = glm::dvec3(t.p[c]) - origin;
        const double d = glm::dot(n, q);
        // The rounding of n, q and the dot product stays under 16 units of 2^-53
        // relative to these magnitudes; the margin keeps a thousand times that.
        const double margin = 1e-12 * n1 * (std::fabs(q.x) + std::fabs(q.y) + std::fabs(q.z));
        const int here = d > margin ? 1 : d < -margin ? -1 : 0;
        if (here == 0 || (side != 0 && here != side)) return false;
        side = here;
    }
    return side != 0;
}

// Within about 8 degrees, by their corners in double (a choice of order, not of
// outcome).
bool nearly_parallel(const ContactTriangle& a, const ContactTriangle& b) {
    auto normal = [](const ContactTriangle& t) {
        return glm::cross(glm::dvec3(t.p[1]) - glm::dvec3(t.p[0]), glm::dvec3(t.p[2]) - glm::dvec3(t.p[0]));
    };
    const glm::dvec3 na = normal(a), nb = normal(b);
    const double d = glm::dot(na, nb);
    return d * d > 0.98 * glm::dot(na, na) * glm::dot(nb, nb);
}

bool triangles_meet(const ContactTriangle& a, const ContactTriangle& b) {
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

int corner_of(const ContactTriangle& t, std::uint32_t vertex) {
    for (int i = 0; i < 3; ++i)
        if (t.v[i] == vertex) return i;
    return -1;
}

// Triangles sharing the corner at a.p[i] and b.p[j]: they meet elsewhere exactly when
// the side of one facing the shared corner meets the other (near the corner each is
// the cone of its two edges there, and a ray in both cones leaves the shorter of the
// two triangles through that side).
bool meet_beyond_corner(const ContactTriangle& a, int i, const ContactTriangle& b, int j) {
    auto far_side_meets = [](const ContactTriangle& s, int corner, const ContactTriangle& t) {
        const glm::vec3 p = s.p[(corner + 1) % 3], q = s.p[(corner + 2) % 3];
        return segment_meets_triangle(p, q, orientation(t.p[0], t.p[1], t.p[2], p),
                                      orientation(t.p[0], t.p[1], t.p[2], q), t.p, t.axis);
    };
    return far_side_meets(a, i, b) || far_side_meets(b, j, a);
}

// Triangles sharing the edge from a.p[i] to the next corner, with the corners a.p[k]
// and b.p[l] off it: apart from their planes' common line they meet only when coplanar
// with the two off corners on one side of the edge.
bool overlap_beyond_edge(const ContactTriangle& a, int i, int k, const ContactTriangle& b, int l) {
    // Seen along a.axis first: apart there, they are apart in any plane (and cheaply
    // told apart, where a mesh's neighbours lie flat).
    const glm::vec3 u = a.p[i], w = a.p[(i + 1) % 3];
    const glm::vec2 u2 = project(u, a.axis), w2 = project(w, a.axis);
    if (orientation_2d(u2, w2, project(a.p[k], a.axis)) != orientation_2d(u2, w2, project(b.p[l], a.axis)))
        return false;
    return orientation(u, w, a.p[k], b.p[l]) == 0;
}

}  // namespace

bool improper_contact(const ContactTriangle& a, const ContactTriangle& b) {
    int shared = 0;
    for (int i = 0; i < 3; ++i) shared += corner_of(b, a.v[i]) >= 0;
    if (shared == 3) return true;
    if (surely_off_plane(a, b) || surely_off_plane(b, a)) return false;
    // Nearly parallel, as a mesh's neighbours mostly are, the tests in space come near
    // zero and turn exact; seen along a's axis they are told apart quickly.
    if (shared < 2 && nearly_parallel(a, b) && apart_seen_along(a, b)) return false;
    return improper_contact_by_cases(a, b);
}

bool improper_contact_by_cases(const ContactTriangle& a, const ContactTriangle& b) {
    std::array<int, 3> in_b{};
    int shared = 0;
    for (int i = 0; i < 3; ++i) {
        in_b[i] = corner_of(b, a.v[i]);
        shared += in_b[i] >= 0;
    }
    if (shared == 3) return true;
    if (shared == 0) return triangles_meet(a, b);
    if (shared == 1) {
        const int i = int(std::find_if(in_b.begin(), in_b.end(), [](int j) { return j >= 0; }) - in_b.begin());
        return meet_beyond_corner(a, i, b, in_b[i]);
    }
    const int k = int(std::find(in_b.begin(), in_b.end(), -1) - in_b.begin());  // a's corner off the edge
    const int l = 3 - in_b[(k + 1) % 3] - in_b[(k + 2) % 3];                     // b's
    return overlap_beyond_edge(a, (k + 1) % 3, k, b, l);
}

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

ContactTriangle contact_triangle(const std::array<std::uint32_t, 3>& vertices, const std::array<glm::vec3, 3>& corners) {
    return {vertices, corners, flat_axis(corners)};
}

}  // namespace imp
