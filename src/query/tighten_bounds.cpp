#include "query/tighten_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <vector>

#include "tape/evaluators.hpp"

namespace imp {

namespace {

struct Box {
    glm::dvec3 lo, hi;
    double lower_bound = 0.0;   // of f over the box, from interval arithmetic
    double size() const { return std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}); }
    glm::dvec3 center() const { return 0.5 * (lo + hi); }
};

class SideSearch {
public:
    SideSearch(const Tape& tape, const BoundsSearch& options, Box region)
        : intervals_(tape), points_(tape), options_(options), region_(region) {}

    // The furthest extent along axis in direction sign (+1: max of hi, -1: min of lo)
    // that inside points may reach, and whether candidates reached the region's end.
    // Empty (nullopt) when no point of the region can be inside.
    struct Side {
        double coordinate;
        bool reaches_end;
    };
    std::optional<Side> search(int axis, int sign, bool open) {
        auto key = [&](const Box& b) { return sign > 0 ? b.hi[axis] : -b.lo[axis]; };
        auto depth = [&](const Box& b) { return b.hi[axis] - b.lo[axis]; };
        // Furthest out first; among equals the thinnest, so the search dives.
        auto later = [&](const Box& a, const Box& b) {
            if (key(a) != key(b)) return key(a) < key(b);
            return depth(a) > depth(b);
        };
        std::priority_queue<Box, std::vector<Box>, decltype(later)> queue(later);
        if (candidate(region_)) queue.push(region_);
        const double end = key(region_);
        const double open_depth = depth(region_) / 1024.0;
        for (std::size_t splits = 0; !queue.empty(); ++splits) {
            const Box b = queue.top();
            const bool at_end = key(b) >= end;
            // Thin enough: a fraction of the shape's size, or of the distance from the
            // origin where that is less (a half-space's closed side is as big as the
            // domain, but its position is known to a fraction of a unit).
            const double scale = std::min(hull_size(), std::max(1.0, std::fabs(key(b))));
            const double enough = std::max(options_.resolution * scale, 1e-12 * region_.size());
            if (splits >= options_.max_splits || depth(b) <= enough ||
                (open && at_end && depth(b) <= open_depth))
                return Side{sign > 0 ? b.hi[axis] : b.lo[axis], at_end};
            queue.pop();
            for (const Box& c : split(b, axis)) queue.push(c);
        }
        return std::nullopt;
    }

private:
    // Halves b along one axis and returns the halves that may hold inside points. The
    // axis is the one whose split tells most: first one that rules a half out (the
    // searched axis tried first); else the one that raises a half's interval lower
    // bound the most; else the longest. Only the searched axis and axes at least an
    // eighth of the longest compete on gain, so that small gains along an already
    // thin axis cannot starve the others. Splitting only where the field varies keeps
    // a half-space's search one-dimensional instead of a growing octree.
    std::vector<Box> split(const Box& b, int search_axis) {
        std::vector<Box> kept[3];
        double gain[3] = {0.0, 0.0, 0.0};
        const glm::dvec3 extent = b.hi - b.lo;
        const double longest_extent = std::max({extent.x, extent.y, extent.z});
        for (int k = 0; k < 3; ++k) {
            const int a = (search_axis + k) % 3;
            const double mid = 0.5 * (b.lo[a] + b.hi[a]);
            Box lower = b, upper = b;
            lower.hi[a] = mid;
            upper.lo[a] = mid;
            for (Box* half : {&lower, &upper}) {
                if (!candidate(*half)) continue;
                kept[a].push_back(*half);
                gain[a] = std::max(gain[a], half->lower_bound - b.lower_bound);
            }
            if (kept[a].size() < 2) return kept[a];
        }
        int best = -1, longest = search_axis;
        for (int k = 0; k < 3; ++k) {
            const int a = (search_axis + k) % 3;
            if (extent[a] > extent[longest]) longest = a;
            const bool competes = a == search_axis || extent[a] >= longest_extent / 8.0;
            if (competes && gain[a] > 0.0 && (best < 0 || gain[a] > gain[best])) best = a;
        }
        return kept[best >= 0 ? best : longest];
    }

    // Might the box hold an inside point? Records the box's interval lower bound, and
    // grows the hull of known inside points (box centres with f < 0), which sets the
    // scale the search stops at.
    bool candidate(Box& b) {
        b.lower_bound = intervals_.eval(b.lo, b.hi).lo;
        if (b.lower_bound > 0.0) return false;
        const glm::dvec3 c = b.center();
        if (points_.eval(c) < 0.0) {
            hull_lo_ = glm::min(hull_lo_, c);
            hull_hi_ = glm::max(hull_hi_, c);
        }
        return true;
    }

    double hull_size() const {
        if (hull_lo_.x > hull_hi_.x) return 0.0;
        const glm::dvec3 d = hull_hi_ - hull_lo_;
        return std::max({d.x, d.y, d.z});
    }

    IntervalEvaluator intervals_;
    PointEvaluator points_;
    const BoundsSearch& options_;
    Box region_;
    glm::dvec3 hull_lo_{std::numeric_limits<double>::infinity()};
    glm::dvec3 hull_hi_{-std::numeric_limits<double>::infinity()};
};

// One search of all six sides over +-domain along the rule box's open sides.
// Sides the rules leave open and candidates reach the end of stay infinite.
std::optional<Bounds> search_sides(const Tape& tape, const Bounds& rule, const BoundsSearch& options,
                                   double domain) {
    Box region;
    bool open_lo[3], open_hi[3];
    for (int i = 0; i < 3; ++i) {
        open_lo[i] = !std::isfinite(rule.lo[i]);
        open_hi[i] = !std::isfinite(rule.hi[i]);
        // Further out than the domain when a finite side lies beyond it.
        region.lo[i] = open_lo[i] ? std::min(-domain, open_hi[i] ? -domain : rule.hi[i] - domain)
                                  : rule.lo[i];
        region.hi[i] = open_hi[i] ? std::max(domain, region.lo[i] + domain) : rule.hi[i];
    }
    SideSearch search(tape, options, region);
    Bounds out;
    const double inf = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 3; ++axis) {
        for (int sign : {-1, 1}) {
            const bool open = sign > 0 ? open_hi[axis] : open_lo[axis];
            const auto side = search.search(axis, sign, open);
            if (!side) return std::nullopt;
            (sign > 0 ? out.hi : out.lo)[axis] = open && side->reaches_end ? sign * inf : side->coordinate;
        }
    }
    return out;
}

}  // namespace

Bounds tightened_bounds(const Tape& tape, const Bounds& rule, const BoundsSearch& options) {
    if (rule.is_empty()) return Bounds::nothing();
    const auto found = search_sides(tape, rule, options, options.domain);
    if (!found) return Bounds::nothing();
    Bounds out = *found;
    if (out.is_bounded()) return out;
    // Something reaches the end of the domain, so a side found closed may only be
    // closed inside it: x^2 + y^2 < z stays within |x| < 1000 while z < 1e6. Search
    // again a thousand times further out; a side that moves with the domain is open.
    const auto wider = search_sides(tape, rule, options, options.domain * 1e3);
    if (!wider) return out;
    const double inf = std::numeric_limits<double>::infinity();
    auto moved = [](double near, double far) {
        return std::isfinite(near) && std::fabs(far) > 2.0 * std::fabs(near) + 1.0;
    };
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(rule.lo[i]) && moved(out.lo[i], wider->lo[i])) out.lo[i] = -inf;
        if (!std::isfinite(rule.hi[i]) && moved(out.hi[i], wider->hi[i])) out.hi[i] = inf;
    }
    return out;
}

}  // namespace imp
