#include "field/profiles.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <unordered_set>
#include <vector>

#include "field/field_builders.hpp"
#include "field/transforms.hpp"
#include "field/warps.hpp"

namespace imp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Bounds plane_box(glm::dvec2 lo, glm::dvec2 hi) { return Bounds::box({lo, -kInf}, {hi, kInf}); }

Profile centred(Profile p, glm::dvec2 center) {
    build::require_finite(glm::dvec3(center, 0.0), "centre");
    if (center != glm::dvec2(0.0)) p.region = move_shape(p.region, {center, 0.0});
    return p;
}

void require_positive_size(glm::dvec2 size) {
    if (!(size.x > 0.0) || !(size.y > 0.0) || !std::isfinite(size.x) || !std::isfinite(size.y))
        throw ShapeError("size must have positive, finite sides (got (" + build::show(size.x) + ", " +
                         build::show(size.y) + "))");
}

NodeId rect_distance(Graph& g, glm::dvec2 half) {
    return build::slab_distance(g, {g.sub(g.abs(g.x()), g.constant(half.x)), g.sub(g.abs(g.y()), g.constant(half.y))});
}

}  // namespace

Profile make_circle(std::shared_ptr<Graph> g, double r, glm::dvec2 center) {
    build::require_positive(r, "radius");
    Graph& gr = *g;
    const NodeId f = gr.sub(build::length(gr, {gr.x(), gr.y()}), gr.constant(r));
    return centred({build::make_shape(g, f, plane_box(glm::dvec2(-r), glm::dvec2(r)), 1.0, "circle")}, center);
}

Profile make_rect(std::shared_ptr<Graph> g, glm::dvec2 size, glm::dvec2 center) {
    require_positive_size(size);
    const glm::dvec2 half = size / 2.0;
    return centred({build::make_shape(g, rect_distance(*g, half), plane_box(-half, half), 1.0, "rect")}, center);
}

Profile make_rounded_rect(std::shared_ptr<Graph> g, glm::dvec2 size, double radius, glm::dvec2 center) {
    require_positive_size(size);
    build::require_finite(radius, "radius");
    const glm::dvec2 half = size / 2.0;
    const double limit = std::min(half.x, half.y);
    if (radius < 0.0 || radius > limit)
        throw ShapeError("radius must be between 0 and half the shorter side, " + build::show(limit) + " (got " +
                         build::show(radius) + ")");
    Graph& gr = *g;
    const NodeId f = gr.sub(rect_distance(gr, half - glm::dvec2(radius)), gr.constant(radius));
    return centred({build::make_shape(g, f, plane_box(-half, half), 1.0, "rounded_rect")}, center);
}

// ---- polygon

namespace {

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

std::string point_text(std::size_t i) { return "point " + std::to_string(i + 1); }

// Whether closed segments ab and cd share a point.
bool segments_meet(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
    const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
    const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
    auto on = [](glm::dvec2 p, glm::dvec2 q, glm::dvec2 r, double side) {   // r on segment pq?
        return side == 0.0 && r.x >= std::min(p.x, q.x) && r.x <= std::max(p.x, q.x) &&
               r.y >= std::min(p.y, q.y) && r.y <= std::max(p.y, q.y);
    };
    return on(a, b, c, d1) || on(a, b, d, d2) || on(c, d, a, d3) || on(c, d, b, d4);
}

std::vector<glm::dvec2> checked_polygon(std::span<const glm::dvec2> given) {
    std::vector<glm::dvec2> v(given.begin(), given.end());
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i].x) || !std::isfinite(v[i].y))
            throw ShapeError(point_text(i) + " is not finite");
    if (v.size() > 1 && v.front() == v.back()) v.pop_back();
    if (v.size() < 3)
        throw ShapeError("a polygon needs at least 3 points (got " + std::to_string(v.size()) + ")");
    if (v.size() > kMaxPolygonPoints)
        throw ShapeError("a polygon may have at most " + std::to_string(kMaxPolygonPoints) + " points (got " +
                         std::to_string(v.size()) + ")");
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i)
        if (v[i] == v[(i + 1) % n])
            throw ShapeError(point_text(i) + " and " + point_text((i + 1) % n) + " are the same point");
    for (std::size_t i = 0; i < n; ++i) {
        // Neighbouring edges meet only at their shared point: not folded back on each other.
        const glm::dvec2 a = v[i], b = v[(i + 1) % n], c = v[(i + 2) % n];
        if (cross(b - a, c - b) == 0.0 && glm::dot(b - a, c - b) < 0.0)
            throw ShapeError("the edges at " + point_text((i + 1) % n) + " fold back on each other");
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) continue;   // neighbours across the closing edge
            if (segments_meet(a, b, v[j], v[(j + 1) % n]))
                throw ShapeError("the polygon crosses itself: the edge from " + point_text(i) + " meets the edge from " +
                                 point_text(j) + "; points must go round the outline once");
        }
    }
    return v;
}

// The nodes combined by a commutative op as a balanced tree: a min over edges then
// lets a box near a few of them simplify the others away in few steps.
NodeId balanced(Graph& g, Op op, std::vector<NodeId> nodes) {
    while (nodes.size() > 1) {
        std::vector<NodeId> next;
        for (std::size_t i = 0; i + 1 < nodes.size(); i += 2) next.push_back(g.binary(op, nodes[i], nodes[i + 1]));
        if (nodes.size() % 2) next.push_back(nodes.back());
        nodes = std::move(next);
    }
    return nodes.front();
}

// The signed distance to the line through an edge, positive on its right (below it,
// for an edge from left to right). The polygon's distance and its trapezoids both use
// this one node per edge, so that near an edge they agree on its sign to the last
// bit, in float as in double: the distance is |line| there, and the sign the line's.
NodeId edge_line(Graph& g, glm::dvec2 a, glm::dvec2 b) {
    if (b.x < a.x || (b.x == a.x && b.y < a.y)) std::swap(a, b);
    const glm::dvec2 d = b - a;
    const glm::dvec2 n = glm::dvec2(d.y, -d.x) / glm::length(d);
    return build::linear(g, {n.x, n.y, 0.0}, -glm::dot(n, a));
}

// The polygon cut into trapezoids between the vertical lines through its vertices:
// in each slab between two neighbouring vertex x coordinates the edges that span it
// alternate between bottom and top sides, and a trapezoid runs on across slabs while
// its two edges do. Their union is the polygon, so the min of their fields (each the
// max of four linear functions) is negative inside it and positive outside, and its
// intervals are tight: a box away from the trapezoids' sides gets a definite sign.
// It is 0 on the polygon's edges and on the trapezoids' shared vertical sides, which
// lie inside. Returns kNoNode if the slabs do not pair up (which a simple polygon
// always does, but rounding might not).
NodeId trapezoid_field(Graph& g, const std::vector<glm::dvec2>& v) {
    struct Edge {
        glm::dvec2 left, right;
    };
    std::vector<Edge> edges;
    std::vector<double> xs;
    for (std::size_t i = 0; i < v.size(); ++i) {
        xs.push_back(v[i].x);
        const glm::dvec2 a = v[i], b = v[(i + 1) % v.size()];
        if (a.x != b.x) edges.push_back(a.x < b.x ? Edge{a, b} : Edge{b, a});
    }
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());

    struct Trapezoid {
        std::size_t bottom, top;
        double x0, x1;
    };
    std::vector<Trapezoid> done, open;
    for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
        const double mid = (xs[k] + xs[k + 1]) / 2.0;
        std::vector<std::pair<double, std::size_t>> crossing;
        for (std::size_t e = 0; e < edges.size(); ++e) {
            const Edge& ed = edges[e];
            if (ed.left.x <= xs[k] && ed.right.x >= xs[k + 1])
                crossing.push_back({ed.left.y + (mid - ed.left.x) * (ed.right.y - ed.left.y) / (ed.right.x - ed.left.x), e});
        }
        if (crossing.size() % 2) return kNoNode;
        std::sort(crossing.begin(), crossing.end());
        std::vector<Trapezoid> next;
        for (std::size_t c = 0; c < crossing.size(); c += 2) {
            Trapezoid t{crossing[c].second, crossing[c + 1].second, xs[k], xs[k + 1]};
            for (const Trapezoid& o : open)
                if (o.bottom == t.bottom && o.top == t.top) t.x0 = o.x0;
            next.push_back(t);
        }
        for (const Trapezoid& o : open) {
            const bool continues = std::any_of(next.begin(), next.end(), [&](const Trapezoid& t) {
                return t.bottom == o.bottom && t.top == o.top;
            });
            if (!continues) done.push_back(o);
        }
        open = std::move(next);
    }
    done.insert(done.end(), open.begin(), open.end());

    // Signed distance to an edge's line, positive below it (above it for `above`).
    std::vector<NodeId> pieces;
    for (const Trapezoid& t : done) {
        const NodeId sides = g.max(g.sub(g.constant(t.x0), g.x()), g.sub(g.x(), g.constant(t.x1)));
        const NodeId below_bottom = edge_line(g, edges[t.bottom].left, edges[t.bottom].right);
        const NodeId above_top = g.neg(edge_line(g, edges[t.top].left, edges[t.top].right));
        pieces.push_back(g.max(sides, g.max(below_bottom, above_top)));
    }
    return balanced(g, Op::Min, pieces);
}

NodeId polygon_distance(Graph& g, const std::vector<glm::dvec2>& v) {
    const std::size_t n = v.size();
    std::vector<NodeId> squared;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec2 a = v[i], b = v[(i + 1) % n], e = b - a;
        const double length = glm::length(e);
        // The squared distance to the edge: across its line, plus along it past its
        // ends (0 between them, exactly).
        const NodeId along = build::linear(g, {e.x / length, e.y / length, 0.0}, -glm::dot(a, e) / length);
        const NodeId past = g.max(g.max(g.neg(along), g.sub(along, g.constant(length))), g.constant(0.0));
        squared.push_back(g.add(g.square(edge_line(g, a, b)), g.square(past)));
    }
    const NodeId inside = trapezoid_field(g, v);
    if (inside == kNoNode) throw ShapeError("the polygon's edges could not be sorted into an inside and an outside");
    // The sign of the trapezoid field, as exactly -1, 0 or +1 with no derivative (the
    // factor saturates the clamp for any |field| above 1e-300); where it is 0 off the
    // edges the point lies inside, so 0 counts as -1.
    const NodeId unit = g.unary(Op::Round, g.min(g.max(build::scaled(g, 1e300, inside), g.constant(-1.0)),
                                                 g.constant(1.0)));
    const NodeId sign = g.sub(g.add(unit, g.abs(unit)), g.constant(1.0));
    // The square root is kept off 0, as in slab_distance: exactly on an edge the value
    // is 1e-100 and the derivatives are 0 rather than 0/0.
    constexpr double kTiny = 1e-100;
    const NodeId distance = g.sqrt(g.max(balanced(g, Op::Min, squared), g.constant(kTiny * kTiny)));
    return g.mul(sign, distance);
}

}  // namespace

Profile make_polygon(std::shared_ptr<Graph> g, std::span<const glm::dvec2> points) {
    const std::vector<glm::dvec2> v = checked_polygon(points);
    glm::dvec2 lo(kInf), hi(-kInf);
    for (glm::dvec2 p : v) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return {build::make_shape(g, polygon_distance(*g, v), plane_box(lo, hi), 1.0, "polygon")};
}

// ---- extrude and revolve

Shape extrude_profile(const Profile& p, double height, double twist_degrees, double scale) {
    build::require_positive(height, "height");
    build::require_finite(twist_degrees, "twist");
    if (!(scale >= 0.0) || !std::isfinite(scale))
        throw ShapeError("scale must be a non-negative number (got " + build::show(scale) + ")");
    const Shape& s = p.region;
    Graph& g = *s.graph;
    const NodeId across = g.sub(g.abs(g.sub(g.z(), g.constant(height / 2.0))), g.constant(height / 2.0));
    Bounds box = s.bounds;
    if (!box.is_empty()) {
        box.lo.z = 0.0;
        box.hi.z = height;
    }
    // Outside the box either the profile's field or |z - h/2| - h/2 is positive, and
    // the slab distance is the length of the positive ones.
    Shape out = build::make_shape(s.graph, build::slab_distance(g, {s.node, across}), box, std::min(s.growth, 1.0),
                                  "extrude");
    if (scale != 1.0) out = taper_shape(out, (scale - 1.0) / height);
    if (twist_degrees != 0.0) out = twist_shape(out, twist_degrees / height);
    out.kind = "extrude";
    return out;
}

Shape revolve_profile(const Profile& p) {
    const Shape& s = p.region;
    if (!s.bounds.is_empty() && s.bounds.hi.x <= 0.0)
        throw ShapeError("the profile lies at x <= 0, and revolve turns only its part at x > 0 about the z axis; "
                         "move it to positive x");
    Graph& g = *s.graph;
    // The distance from the axis, kept off 0 by a hair: on the axis itself its
    // derivatives are then those of the smooth surface of revolution (sqrt(r^2 + e^2)
    // has curvature 1/e there, times the profile's slope ~ e), not 0/0.
    double size = 1.0;
    for (int i = 0; i < 2; ++i)
        for (double v : {s.bounds.lo[i], s.bounds.hi[i]})
            if (std::isfinite(v)) size = std::max(size, std::fabs(v));
    const double hair = 1e-9 * size;
    const NodeId radius = g.sqrt(g.add(g.add(g.square(g.x()), g.square(g.y())), g.constant(hair * hair)));
    const NodeId node = g.remap(s.node, radius, g.z(), g.z());
    Bounds box = Bounds::nothing();
    if (!s.bounds.is_empty()) {
        const double r = s.bounds.hi.x;
        box = Bounds::box({-r, -r, s.bounds.lo.y}, {r, r, s.bounds.hi.y});
    }
    // f(p) >= g * dist((r, z), profile box) >= g * dist(p, the cylinder of radius hi.x
    // over the profile's y range), and that cylinder lies in the box.
    return build::make_shape(s.graph, node, box, s.growth, "revolve");
}

// ---- profiles from shapes

bool depends_on_z(const Graph& g, NodeId root) {
    std::unordered_set<NodeId> seen;
    std::vector<NodeId> stack{root};
    while (!stack.empty()) {
        const NodeId id = stack.back();
        stack.pop_back();
        if (!seen.insert(id).second) continue;
        const Node& n = g.node(id);
        if (n.op == Op::Z) return true;
        if (n.a != kNoNode) stack.push_back(n.a);
        if (n.b != kNoNode) stack.push_back(n.b);
    }
    return false;
}

Profile profile_from_shape(Shape s) {
    if (depends_on_z(*s.graph, s.node))
        throw ShapeError("the result would not lie in the xy plane (its field would depend on z)");
    // Nothing depends on z, so nothing can bound it along z.
    s.bounds.lo.z = -kInf;
    s.bounds.hi.z = kInf;
    s.quadric.reset();
    s.meshing_box.reset();
    return {std::move(s)};
}

}  // namespace imp
