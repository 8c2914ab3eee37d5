#include "field/repeats.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "field/axis_frame.hpp"
#include "field/copy_pattern.hpp"
#include "field/csg.hpp"
#include "field/field_builders.hpp"
#include "field/transforms.hpp"
#include "field/warps.hpp"

namespace imp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const char* const kAxisNames[] = {"x", "y", "z"};

// The point is folded into the cell of its nearest copy (cells are centred on the
// copies, so the cuts fall in the gaps between them and a box around one copy sees
// that copy alone). Copies j with -reach <= j <= reach reach into the cell: copy j
// covers the points within width/2 of its centre, j cells away.
int reaching_neighbours(double width, double cell) {
    return std::max(0, static_cast<int>(std::ceil(0.5 + width / (2.0 * cell))) - 1);
}

// Along one axis: the folded coordinate for each copy that reaches into the cell.
struct AxisFold {
    std::vector<NodeId> coordinates;
};

// min over every combination of the axes' folded coordinates.
NodeId min_over_copies(Graph& g, NodeId root, const AxisFold (&folds)[3]) {
    NodeId out = kNoNode;
    for (NodeId qx : folds[0].coordinates)
        for (NodeId qy : folds[1].coordinates)
            for (NodeId qz : folds[2].coordinates) {
                const NodeId copy = g.remap(root, qx, qy, qz);
                out = out == kNoNode ? copy : g.min(out, copy);
            }
    return out;
}

void check_copies(const AxisFold (&folds)[3], const char* what) {
    std::size_t copies = 1;
    for (const AxisFold& f : folds) copies *= f.coordinates.size();
    if (copies > static_cast<std::size_t>(kMaxOverlappingCopies))
        throw ShapeError(std::string("the shape is so much wider than the ") + what + " that " +
                         std::to_string(copies) + " copies overlap in each cell (at most " +
                         std::to_string(kMaxOverlappingCopies) + "); widen the spacing");
}

// The box's centre and width along axis i; throws unless the box is bounded there.
std::pair<double, double> centre_and_width(const Bounds& box, int i) {
    if (!std::isfinite(box.lo[i]) || !std::isfinite(box.hi[i]))
        throw ShapeError(std::string("the shape is unbounded along ") + kAxisNames[i] +
                         ", so its copies along " + kAxisNames[i] + " would overlap everywhere");
    return {(box.lo[i] + box.hi[i]) / 2.0, box.hi[i] - box.lo[i]};
}

void require_spacing(glm::dvec3 spacing) {
    build::require_finite(spacing, "spacing");
    if (spacing == glm::dvec3(0.0)) throw ShapeError("spacing must not be zero along every axis");
}

// A box that straddles the border between two cells folds onto both ends of the cell,
// and its interval then covers the copy in the middle: such boxes, in the gaps
// between copies, are not pruned. (Cutting the cells at the copies instead would
// leave the gaps prunable, but every box around a copy would then keep two copies,
// and those are the boxes the mesher samples.) So the folded field is bounded below by
// growth * (the signed distance to a region holding every copy, grown by 1% of the
// shape's size so that the surface never touches it): max(f, that) is f wherever f
// keeps its growth rate and inside is no deeper than the region (a distance field),
// and its interval settles those boxes outside the region. Without a growth rate
// nothing is added.
NodeId bounded_below(Graph& g, NodeId folded, const Shape& s, const std::vector<NodeId>& region_sides) {
    if (!(s.growth > 0.0) || region_sides.empty()) return folded;
    NodeId region = kNoNode;
    if (region_sides.size() == 1) region = region_sides.front();
    else if (region_sides.size() == 2) region = build::slab_distance(g, {region_sides[0], region_sides[1]});
    else region = build::slab_distance(g, {region_sides[0], region_sides[1], region_sides[2]});
    return g.max(folded, build::scaled(g, s.growth, region));
}

double margin_of(const Bounds& box) {
    double size = 0.0;
    for (int i = 0; i < 3; ++i)
        if (std::isfinite(box.lo[i]) && std::isfinite(box.hi[i])) size = std::max(size, box.hi[i] - box.lo[i]);
    return std::max(0.01 * size, 1e-9);
}

// |p_i - centre| - half-width along each axis where the box is finite.
std::vector<NodeId> box_sides(Graph& g, const Bounds& box) {
    const double m = margin_of(box);
    const NodeId p[3] = {g.x(), g.y(), g.z()};
    std::vector<NodeId> sides;
    for (int i = 0; i < 3; ++i)
        if (std::isfinite(box.lo[i]) && std::isfinite(box.hi[i]))
            sides.push_back(g.sub(g.abs(g.sub(p[i], g.constant((box.lo[i] + box.hi[i]) / 2))),
                                  g.constant((box.hi[i] - box.lo[i]) / 2 + m)));
    return sides;
}

}  // namespace

Shape repeat_shape(const Shape& s, glm::dvec3 spacing) {
    require_spacing(spacing);
    Graph& g = *s.graph;
    if (s.bounds.is_empty()) return s;
    const NodeId p[3] = {g.x(), g.y(), g.z()};
    AxisFold folds[3];
    Bounds box = s.bounds;
    for (int i = 0; i < 3; ++i) {
        if (spacing[i] == 0.0) {
            folds[i].coordinates = {p[i]};
            continue;
        }
        const double cell = std::fabs(spacing[i]);
        const auto [centre, width] = centre_and_width(s.bounds, i);
        // p moved into the cell [centre - cell/2, centre + cell/2).
        const NodeId from = g.constant(centre - cell / 2.0);
        const NodeId folded = g.add(g.binary(Op::Mod, g.sub(p[i], from), g.constant(cell)), from);
        const int reach = reaching_neighbours(width, cell);
        for (int j = -reach; j <= reach; ++j) folds[i].coordinates.push_back(g.sub(folded, g.constant(j * cell)));
        box.lo[i] = -kInf;
        box.hi[i] = kInf;
    }
    check_copies(folds, "spacing");
    // Each copy is s moved by a multiple of the spacing, and the box is open along the
    // repeated axes, so the distance to it depends only on the other coordinates, which
    // every copy shares with p: growth carries over.
    const NodeId folded = bounded_below(g, min_over_copies(g, s.node, folds), s, box_sides(g, box));
    return build::make_shape(s.graph, folded, box, s.growth, "repeat");
}

namespace {

// The copies of a finite repeat whose copies stay apart, for meshing s once: the
// first copy's cell is the slab of its spacing around its box along each repeated
// axis.
std::shared_ptr<const CopyPattern> repeated_copies(const Shape& s, glm::dvec3 spacing, glm::ivec3 counts,
                                                   NodeId whole) {
    auto pattern = std::make_shared<CopyPattern>();
    pattern->whole = whole;
    pattern->first = s;
    pattern->cell = CopyPattern::Cell::box;
    pattern->box = Bounds::everything();
    glm::ivec3 n(1);
    for (int i = 0; i < 3; ++i) {
        if (spacing[i] == 0.0 || counts[i] == 1) continue;
        n[i] = counts[i];
        const double centre = (s.bounds.lo[i] + s.bounds.hi[i]) / 2.0;
        pattern->box.lo[i] = centre - std::fabs(spacing[i]) / 2.0;
        pattern->box.hi[i] = centre + std::fabs(spacing[i]) / 2.0;
    }
    for (int k = 0; k < n.z; ++k)
        for (int j = 0; j < n.y; ++j)
            for (int i = 0; i < n.x; ++i)
                pattern->placements.push_back(translation_matrix(glm::dvec3(i, j, k) * spacing));
    return pattern;
}

}  // namespace

Shape repeat_shape(const Shape& s, glm::dvec3 spacing, glm::ivec3 counts) {
    require_spacing(spacing);
    for (int i = 0; i < 3; ++i)
        if (counts[i] < 1)
            throw ShapeError(std::string("the count along ") + kAxisNames[i] + " must be at least 1 (got " +
                             std::to_string(counts[i]) + ")");
    Graph& g = *s.graph;
    if (s.bounds.is_empty()) return s;
    const NodeId p[3] = {g.x(), g.y(), g.z()};
    AxisFold folds[3];
    bool apart = true;   // no copy reaches into another's cell
    auto spread = [&](Bounds b) {
        for (int i = 0; i < 3; ++i) {
            if (spacing[i] == 0.0 || counts[i] == 1 || b.is_empty()) continue;
            const double run = (counts[i] - 1) * spacing[i];
            b.lo[i] += std::min(0.0, run);
            b.hi[i] += std::max(0.0, run);
        }
        return b;
    };
    for (int i = 0; i < 3; ++i) {
        if (spacing[i] == 0.0 || counts[i] == 1) {
            folds[i].coordinates = {p[i]};
            continue;
        }
        const double cell = spacing[i];
        const auto [centre, width] = centre_and_width(s.bounds, i);
        // The index of the nearest copy, before clamping to the copies there are.
        const NodeId nearest = g.unary(Op::Round, build::scaled(g, 1.0 / cell, g.sub(p[i], g.constant(centre))));
        const int reach = reaching_neighbours(width, std::fabs(cell));
        apart = apart && reach == 0;
        for (int j = -reach; j <= reach; ++j) {
            const NodeId index = g.min(g.max(g.add(nearest, g.constant(j)), g.constant(0.0)),
                                       g.constant(counts[i] - 1.0));
            folds[i].coordinates.push_back(g.sub(p[i], build::scaled(g, cell, index)));
        }
    }
    check_copies(folds, "spacing");
    // Each term is s at p minus one copy's offset, all within the spread box: growth
    // carries over.
    const Bounds box = spread(s.bounds);
    const NodeId folded = bounded_below(g, min_over_copies(g, s.node, folds), s, box_sides(g, box));
    Shape out = build::make_shape(s.graph, folded, box, s.growth, "repeat");
    if (s.meshing_box) out.meshing_box = spread(*s.meshing_box);
    else if (apart) out.copies = repeated_copies(s, spacing, counts, out.node);
    return out;
}

// ---- polar_array

namespace {

constexpr double kPi = std::numbers::pi;

// The box of all n turned copies of `box` about z.
Bounds polar_bounds(const Bounds& box, int n) {
    if (box.is_empty()) return box;
    constexpr int kMostBoxes = 4096;
    if (n > kMostBoxes) return twisted_bounds(box);
    Bounds out = Bounds::nothing();
    for (int k = 0; k < n; ++k) out = out.united(transformed_bounds(box, rotation_matrix({0, 0, 1}, 360.0 * k / n)));
    return out;
}

Shape union_of_turned_copies(const Shape& s, int n) {
    std::vector<Shape> copies;
    for (int k = 0; k < n; ++k) copies.push_back(rotate_shape(s, {0, 0, 1}, 360.0 * k / n));
    Shape out = shape_union(copies);
    out.kind = "polar_array";
    return out;
}

double largest_radius_of(const Bounds& box) {
    return std::hypot(std::max(std::fabs(box.lo.x), std::fabs(box.hi.x)), std::max(std::fabs(box.lo.y), std::fabs(box.hi.y)));
}

// Half the angle the box's xy extent spans seen from the z axis, measured from the
// direction `mid` of its centre; pi when the box holds the axis.
double angular_half_width(const Bounds& box, double mid) {
    if (box.lo.x <= 0.0 && box.hi.x >= 0.0 && box.lo.y <= 0.0 && box.hi.y >= 0.0) return kPi;
    double widest = 0.0;
    for (double x : {box.lo.x, box.hi.x})
        for (double y : {box.lo.y, box.hi.y}) {
            const double d = std::remainder(std::atan2(y, x) - mid, 2.0 * kPi);
            widest = std::max(widest, std::fabs(d));
        }
    return widest;
}

// The copies of a polar array whose copies stay apart, for meshing s once: the first
// copy's cell is its sector, the wedge centred on the direction `mid` of its box.
std::shared_ptr<const CopyPattern> turned_copies(const Shape& s, int n, double mid, NodeId whole) {
    auto pattern = std::make_shared<CopyPattern>();
    pattern->whole = whole;
    pattern->first = s;
    pattern->cell = CopyPattern::Cell::wedge;
    pattern->mid = mid;
    pattern->half_angle = kPi / n;
    for (int k = 0; k < n; ++k) pattern->placements.push_back(rotation_matrix({0, 0, 1}, 360.0 * k / n));
    return pattern;
}

Shape polar_about_z(const Shape& s, int n) {
    if (n == 1 || s.bounds.is_empty()) return s;
    for (int i = 0; i < 2; ++i)
        if (!std::isfinite(s.bounds.lo[i]) || !std::isfinite(s.bounds.hi[i]))
            throw ShapeError(std::string("the shape is unbounded along ") + kAxisNames[i] +
                             ", so its turned copies would overlap everywhere");
    const double sector = 2.0 * kPi / n;
    const glm::dvec3 centre = (s.bounds.lo + s.bounds.hi) / 2.0;
    const double mid = std::atan2(centre.y, centre.x);
    const int reach = reaching_neighbours(2.0 * angular_half_width(s.bounds, mid), sector);
    if (2 * reach + 1 >= n) {
        // Every copy reaches into every sector (the shape holds the axis, or spans
        // more than a sector): fold nothing.
        if (n > kMaxOverlappingCopies)
            throw ShapeError("the shape reaches the axis or is wider than 360/n degrees, so each of the " +
                             std::to_string(n) + " copies would overlap every sector; at most " +
                             std::to_string(kMaxOverlappingCopies) + " copies can overlap so");
        return union_of_turned_copies(s, n);
    }
    Graph& g = *s.graph;
    // The angle of p from the copy at `mid`, measured so that the branch cut of atan2
    // (at mid + turn + pi) falls between two copies: for even n half a sector on.
    const double turn = n % 2 == 0 ? sector / 2.0 : 0.0;
    const double cs = std::cos(mid + turn), sn = std::sin(mid + turn);
    const NodeId xr = g.add(build::scaled(g, cs, g.x()), build::scaled(g, sn, g.y()));
    const NodeId yr = g.sub(build::scaled(g, cs, g.y()), build::scaled(g, sn, g.x()));
    const NodeId angle = g.add(g.binary(Op::Atan2, yr, xr), g.constant(turn));
    const NodeId nearest = g.unary(Op::Round, build::scaled(g, 1.0 / sector, angle));
    NodeId out = kNoNode;
    for (int j = -reach; j <= reach; ++j) {
        // p turned back by the copy's angle: an exact rotation, whose index has no
        // derivative, so gradients and curvature are those of s at the turned point.
        const NodeId copy_angle = build::scaled(g, sector, g.add(nearest, g.constant(j)));
        const NodeId c = g.unary(Op::Cos, copy_angle), si = g.unary(Op::Sin, copy_angle);
        const NodeId u = g.add(g.mul(g.x(), c), g.mul(g.y(), si));
        const NodeId v = g.sub(g.mul(g.y(), c), g.mul(g.x(), si));
        const NodeId copy = g.remap(s.node, u, v, g.z());
        out = out == kNoNode ? copy : g.min(out, copy);
    }
    // The region every copy lies in: the ring between the box's nearest and furthest
    // distance from the axis, over its z range.
    const Bounds& b = s.bounds;
    const double m = margin_of(b);
    const double dx = std::max({b.lo.x, -b.hi.x, 0.0}), dy = std::max({b.lo.y, -b.hi.y, 0.0});
    const double inner = std::hypot(dx, dy) - m, outer = largest_radius_of(b) + m;
    const NodeId radius = g.sqrt(g.max(g.add(g.square(g.x()), g.square(g.y())), g.constant(1e-200)));
    std::vector<NodeId> ring{g.sub(radius, g.constant(outer))};
    if (inner > 0.0) ring.push_back(g.sub(g.constant(inner), radius));
    if (std::isfinite(b.lo.z) && std::isfinite(b.hi.z))
        ring.push_back(g.sub(g.abs(g.sub(g.z(), g.constant((b.lo.z + b.hi.z) / 2))), g.constant((b.hi.z - b.lo.z) / 2 + m)));
    out = bounded_below(g, out, s, ring);
    Shape result = build::make_shape(s.graph, out, polar_bounds(s.bounds, n), s.growth, "polar_array");
    if (s.meshing_box) result.meshing_box = polar_bounds(*s.meshing_box, n);
    else if (reach == 0) result.copies = turned_copies(s, n, mid, result.node);
    return result;
}

}  // namespace

Shape polar_array_shape(const Shape& s, int n, glm::dvec3 axis) {
    if (n < 1) throw ShapeError("the number of copies must be at least 1 (got " + std::to_string(n) + ")");
    return about_axis(s, axis, [n](const Shape& t) { return polar_about_z(t, n); });
}

}  // namespace imp
