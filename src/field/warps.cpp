#include "field/warps.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "field/adopt.hpp"
#include "field/axis_frame.hpp"
#include "field/csg.hpp"
#include "field/field_builders.hpp"
#include "field/transforms.hpp"

namespace imp {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

double radians(double degrees) { return degrees * (kPi / 180.0); }

// s's field at q(p) = (u, v, w), with a new box and growth rate.
Shape warped(const Shape& s, NodeId u, NodeId v, NodeId w, Bounds bounds, double growth, const char* kind) {
    return build::make_shape(s.graph, s.graph->remap(s.node, u, v, w), bounds, growth, kind);
}

std::optional<Bounds> warped_box(const std::optional<Bounds>& box, Bounds (*rule)(const Bounds&)) {
    if (!box) return std::nullopt;
    const Bounds out = rule(*box);
    if (!out.is_bounded() || out.is_empty()) return std::nullopt;
    return out;
}

// The largest distance from the z axis of a point of the box's xy extent.
double largest_radius(const Bounds& box) {
    const double rx = std::max(std::fabs(box.lo.x), std::fabs(box.hi.x));
    const double ry = std::max(std::fabs(box.lo.y), std::fabs(box.hi.y));
    return std::hypot(rx, ry);
}

Shape twist_about_z(const Shape& s, double degrees_per_unit) {
    Graph& g = *s.graph;
    const NodeId angle = build::scaled(g, radians(degrees_per_unit), g.z());
    const NodeId c = g.unary(Op::Cos, angle), sn = g.unary(Op::Sin, angle);
    // The section at height z is s's turned by +angle, so p is turned back by it.
    const NodeId u = g.add(g.mul(g.x(), c), g.mul(g.y(), sn));
    const NodeId v = g.sub(g.mul(g.y(), c), g.mul(g.x(), sn));
    // Turning about z moves no point's distance to a box that is round about z, and
    // twisted_bounds contains one (the disc of the largest radius): growth carries over.
    Shape out = warped(s, u, v, g.z(), twisted_bounds(s.bounds), s.growth, "twist");
    out.meshing_box = warped_box(s.meshing_box, twisted_bounds);
    return out;
}

}  // namespace

Bounds twisted_bounds(const Bounds& box) {
    if (box.is_empty()) return Bounds::nothing();
    Bounds out = box;
    const double r = largest_radius(box);
    out.lo.x = out.lo.y = -r;
    out.hi.x = out.hi.y = r;
    return out;
}

Shape twist_shape(const Shape& s, double degrees_per_unit, glm::dvec3 axis) {
    build::require_finite(degrees_per_unit, "twist rate");
    if (degrees_per_unit == 0.0) return s;
    return about_axis(s, axis, [&](const Shape& t) { return twist_about_z(t, degrees_per_unit); });
}

// ---- bend

namespace {

struct BendRange {
    double theta_lo, theta_hi;   // angles about the bend's centre, within [-pi, pi]
    double rho_lo, rho_hi;       // distances from the centre line
    bool empty = false;
};

// Where the points of an object box go: object (u, v, w) lies at angle k u and at
// distance R - w from the centre line x = 0, z = R.
BendRange bend_range(const Bounds& box, double k) {
    const double R = 1.0 / k;
    BendRange r;
    r.theta_lo = std::max(k * box.lo.x, -kPi);
    r.theta_hi = std::min(k * box.hi.x, kPi);
    r.rho_lo = std::max(0.0, R - box.hi.z);
    r.rho_hi = R - box.lo.z;
    r.empty = box.is_empty() || r.theta_lo > r.theta_hi || r.rho_lo > r.rho_hi;
    return r;
}

}  // namespace

Bounds bent_bounds(const Bounds& box, double k) {
    const BendRange r = bend_range(box, k);
    if (r.empty) return Bounds::nothing();
    Bounds out = Bounds::everything();
    out.lo.y = box.lo.y;
    out.hi.y = box.hi.y;
    if (!std::isfinite(r.rho_hi)) return out;
    // x = rho sin(theta), z = R - rho cos(theta): extremes at the corners of the
    // (theta, rho) range or where theta passes a multiple of pi/2.
    std::vector<double> angles{r.theta_lo, r.theta_hi};
    for (int q = -2; q <= 2; ++q)
        if (q * kPi / 2 > r.theta_lo && q * kPi / 2 < r.theta_hi) angles.push_back(q * kPi / 2);
    out.lo.x = out.lo.z = kInf;
    out.hi.x = out.hi.z = -kInf;
    const double R = 1.0 / k;
    for (double t : angles)
        for (double rho : {r.rho_lo, r.rho_hi}) {
            const double x = rho * std::sin(t), z = R - rho * std::cos(t);
            out.lo.x = std::min(out.lo.x, x);
            out.hi.x = std::max(out.hi.x, x);
            out.lo.z = std::min(out.lo.z, z);
            out.hi.z = std::max(out.hi.z, z);
        }
    return out;
}

namespace {

Shape bend_up(const Shape& s, double k) {
    Graph& g = *s.graph;
    const double R = 1.0 / k;
    const NodeId below_centre = g.sub(g.constant(R), g.z());
    const NodeId rho = build::length(g, {g.x(), below_centre});
    const NodeId theta = g.binary(Op::Atan2, g.x(), below_centre);
    const NodeId u = build::scaled(g, R, theta);
    const NodeId w = g.sub(g.constant(R), rho);
    // Growth: from p outside the box, a path to the bent box runs radially (length
    // dw), along an arc of radius at most rho_hi (k rho_hi du) and along y (dv), so
    // dist(p, box) <= sqrt(2 + (k rho_hi)^2) * dist(q, object box).
    const BendRange range = bend_range(s.bounds, k);
    const double growth = range.empty || !std::isfinite(range.rho_hi)
                              ? 0.0
                              : s.growth / std::sqrt(2.0 + std::pow(k * range.rho_hi, 2));
    Shape out = warped(s, u, g.y(), w, bent_bounds(s.bounds, k), growth, "bend");
    if (s.meshing_box) {
        const Bounds box = bent_bounds(*s.meshing_box, k);
        if (box.is_bounded() && !box.is_empty()) out.meshing_box = box;
    }
    return out;
}

}  // namespace

Shape bend_shape(const Shape& s, double degrees_per_unit) {
    build::require_finite(degrees_per_unit, "bend rate");
    if (degrees_per_unit == 0.0) return s;
    const double k = radians(degrees_per_unit);
    if (k > 0.0) return bend_up(s, k);
    // Bending down is bending the mirror image up, mirrored back.
    const glm::dmat4 flip = mirror_matrix({0, 0, 1});
    return transform_shape(bend_up(transform_shape(s, flip), -k), flip, "bend");
}

// ---- taper

namespace {

// The z range where the factor 1 + rate z is positive, within the box's z range, and
// whether the box reaches the apex (where the factor is 0).
struct TaperRange {
    double z0, z1;
    bool reaches_apex;
};

TaperRange taper_range(const Bounds& box, double rate) {
    const double apex = -1.0 / rate;
    TaperRange r{box.lo.z, box.hi.z, rate > 0.0 ? box.lo.z <= apex : box.hi.z >= apex};
    if (rate > 0.0) r.z0 = std::max(r.z0, apex);
    else r.z1 = std::min(r.z1, apex);
    return r;
}

Bounds tapered_bounds(const Bounds& box, double rate) {
    const TaperRange r = taper_range(box, rate);
    if (box.is_empty() || r.z0 > r.z1) return Bounds::nothing();
    Bounds out = box;
    out.lo.z = r.z0;
    out.hi.z = r.z1;
    const double f0 = 1.0 + rate * r.z0, f1 = 1.0 + rate * r.z1;   // the factors at the ends
    const double small = std::min(f0, f1), large = std::max(f0, f1);
    for (int i = 0; i < 2; ++i) {
        const double lo = box.lo[i], hi = box.hi[i];
        out.lo[i] = lo >= 0.0 ? small * lo : large * lo;
        out.hi[i] = hi <= 0.0 ? small * hi : large * hi;
        if (std::isnan(out.lo[i])) out.lo[i] = 0.0;   // 0 * inf: the side stays at 0
        if (std::isnan(out.hi[i])) out.hi[i] = 0.0;
    }
    return out;
}

}  // namespace

Shape taper_shape(const Shape& s, double rate) {
    build::require_finite(rate, "taper rate");
    if (rate == 0.0) return s;
    Graph& g = *s.graph;
    const double apex = -1.0 / rate;
    const TaperRange range = taper_range(s.bounds, rate);

    // Clamping z to the shape's range changes nothing where the shape is, keeps the
    // factor positive, and bounds it (which the growth rate below needs).
    NodeId z = g.z();
    if (std::isfinite(range.z0)) z = g.max(z, g.constant(range.z0));
    if (std::isfinite(range.z1)) z = g.min(z, g.constant(range.z1));
    NodeId factor = g.add(g.constant(1.0), build::scaled(g, rate, z));
    // At the apex the factor is 0: keep the division finite there.
    if (range.reaches_apex) factor = g.max(factor, g.constant(1e-300));
    NodeId node = g.remap(s.node, g.div(g.x(), factor), g.div(g.y(), factor), g.z());
    // Past the apex the sections would turn inside out: the shape ends there.
    if (range.reaches_apex)
        node = g.max(node, rate > 0.0 ? g.sub(g.constant(apex), g.z()) : g.sub(g.z(), g.constant(apex)));

    const Bounds box = tapered_bounds(s.bounds, rate);
    // Growth: with q = (x / f, y / f, z) and f <= its largest value F, x and y each move
    // by at most F du + |rate| U dz towards the image of the nearest object point
    // (U: the object's largest |x| or |y|), and z by dz.
    double growth = 0.0;
    if (!range.reaches_apex && !box.is_empty()) {
        const double large = std::max(1.0 + rate * range.z0, 1.0 + rate * range.z1);
        const double ux = std::max(std::fabs(s.bounds.lo.x), std::fabs(s.bounds.hi.x));
        const double uy = std::max(std::fabs(s.bounds.lo.y), std::fabs(s.bounds.hi.y));
        const double slope = 1.0 + std::fabs(rate) * (ux + uy);
        if (std::isfinite(large) && std::isfinite(slope))
            growth = s.growth / std::sqrt(2.0 * large * large + slope * slope);
    }
    Shape out = build::make_shape(s.graph, node, box, growth, "taper");
    if (s.meshing_box) {
        const Bounds mbox = tapered_bounds(*s.meshing_box, rate);
        if (mbox.is_bounded() && !mbox.is_empty()) out.meshing_box = mbox;
    }
    return out;
}

// ---- elongate

Shape elongate_shape(const Shape& s, glm::dvec3 lengths) {
    build::require_finite(lengths, "lengths");
    if (lengths.x < 0.0 || lengths.y < 0.0 || lengths.z < 0.0)
        throw ShapeError("lengths must not be negative (got " + build::show(lengths) + ")");
    Graph& g = *s.graph;
    const glm::dvec3 half = lengths / 2.0;
    NodeId q[3] = {g.x(), g.y(), g.z()};
    for (int i = 0; i < 3; ++i) {
        if (half[i] == 0.0) continue;
        const NodeId clamped = g.min(g.max(q[i], g.constant(-half[i])), g.constant(half[i]));
        q[i] = g.sub(q[i], clamped);
    }
    // p - q lies in [-half, half], so p is within the padded box whenever q is in s's:
    // and dist(p, padded box) <= dist(q, box), so growth carries over.
    auto grow = [&](const Bounds& b) { return b.is_empty() ? b : Bounds::box(b.lo - half, b.hi + half); };
    Shape out = warped(s, q[0], q[1], q[2], grow(s.bounds), s.growth, "elongate");
    if (s.meshing_box) out.meshing_box = grow(*s.meshing_box);
    return out;
}

// ---- symmetric

namespace {

glm::dvec3 unit_normal(glm::dvec3 n) {
    build::require_finite(n, "normal");
    const double largest = std::max({std::fabs(n.x), std::fabs(n.y), std::fabs(n.z)});
    if (!(largest > 0.0)) throw ShapeError("normal must not be the zero vector");
    return glm::normalize(n / largest);
}

// The box of the kept half of `box` and its mirror image.
Bounds symmetric_bounds(const Bounds& box, glm::dvec3 n, int axis) {
    if (box.is_empty()) return box;
    if (axis < 0) return box.united(transformed_bounds(box, mirror_matrix(n)));
    Bounds out = box;
    if (n[axis] > 0.0) {
        const double far = std::max(box.hi[axis], 0.0);
        out.lo[axis] = -far;
        out.hi[axis] = far;
    } else {
        const double far = std::max(-box.lo[axis], 0.0);
        out.lo[axis] = -far;
        out.hi[axis] = far;
    }
    return out;
}

}  // namespace

Shape symmetric_shape(const Shape& s, glm::dvec3 normal) {
    const glm::dvec3 n = unit_normal(normal);
    Graph& g = *s.graph;
    int axis = -1;
    for (int i = 0; i < 3; ++i)
        if (n[(i + 1) % 3] == 0.0 && n[(i + 2) % 3] == 0.0) axis = i;
    NodeId q[3] = {g.x(), g.y(), g.z()};
    if (axis >= 0) {
        const NodeId folded = g.abs(q[axis]);
        q[axis] = n[axis] > 0.0 ? folded : g.neg(folded);
    } else {
        const NodeId behind = g.min(build::linear(g, n, 0.0), g.constant(0.0));
        for (int i = 0; i < 3; ++i)
            if (n[i] != 0.0) q[i] = g.sub(q[i], build::scaled(g, 2.0 * n[i], behind));
    }
    // q is p or its mirror image, and the box holds both images of s's box.
    Shape out = warped(s, q[0], q[1], q[2], symmetric_bounds(s.bounds, n, axis), s.growth, "symmetric");
    if (s.meshing_box) out.meshing_box = symmetric_bounds(*s.meshing_box, n, axis);
    return out;
}

// ---- morph

Shape morph_shapes(const Shape& a, const Shape& other, double t) {
    build::require_finite(t, "t");
    if (t == 0.0) return a;
    const Shape b = adopt(other, a.graph);
    if (t == 1.0) return b;
    Graph& g = *a.graph;
    const NodeId node = g.add(build::scaled(g, 1.0 - t, a.node), build::scaled(g, t, b.node));
    // Between the two (0 <= t <= 1) the blend is >= 0 wherever both fields are, and
    // at least the smaller growth rate times the distance to the union of the boxes.
    const bool between = t > 0.0 && t < 1.0;
    Shape out = build::make_shape(a.graph, node, between ? a.bounds.united(b.bounds) : Bounds::everything(),
                                  between ? std::min(a.growth, b.growth) : 0.0, "morph");
    if (between) out.meshing_box = combined_meshing_box(a, b, Combine::Union);
    return out;
}

}  // namespace imp
