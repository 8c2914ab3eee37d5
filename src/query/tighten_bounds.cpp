#include "query/tighten_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <vector>

#include "query/tape_cache.hpp"
#include "tape/evaluators.hpp"

namespace imp {

namespace {

struct Box {
    glm::dvec3 lo, hi;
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
        // Furthest out first; among equals the smallest, so the search dives.
        auto later = [&](const Box& a, const Box& b) {
            if (key(a) != key(b)) return key(a) < key(b);
            return a.size() > b.size();
        };
        std::priority_queue<Box, std::vector<Box>, decltype(later)> queue(later);
        if (candidate(region_)) queue.push(region_);
        const double end = key(region_);
        const double open_size = region_.size() / 1024.0;
        for (std::size_t splits = 0; !queue.empty(); ++splits) {
            const Box b = queue.top();
            const bool at_end = key(b) >= end;
            const double enough = std::max(options_.resolution * hull_size(),
                                           1e-12 * region_.size());
            if (splits >= options_.max_splits || b.size() <= enough ||
                (open && at_end && b.size() <= open_size))
                return Side{sign > 0 ? b.hi[axis] : b.lo[axis], at_end};
            queue.pop();
            for (int child = 0; child < 8; ++child) {
                Box c;
                const glm::dvec3 mid = b.center();
                for (int i = 0; i < 3; ++i) {
                    const bool upper = (child >> i) & 1;
                    c.lo[i] = upper ? mid[i] : b.lo[i];
                    c.hi[i] = upper ? b.hi[i] : mid[i];
                }
                if (candidate(c)) queue.push(c);
            }
        }
        return std::nullopt;
    }

private:
    // Might the box hold an inside point? Also grows the hull of known inside points
    // (box centres with f < 0), which sets the scale the search stops at.
    bool candidate(const Box& b) {
        if (intervals_.eval(b.lo, b.hi).lo > 0.0) return false;
        const glm::dvec3 c = b.center();
        if (points_.value(c) < 0.0) {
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

}  // namespace

Bounds tightened_bounds(const Shape& s, const BoundsSearch& options) {
    const Bounds& rule = s.bounds;
    if (rule.is_empty()) return Bounds::nothing();
    // Open sides are searched out to +-domain (further when a finite side lies beyond).
    Box region;
    bool open_lo[3], open_hi[3];
    for (int i = 0; i < 3; ++i) {
        open_lo[i] = !std::isfinite(rule.lo[i]);
        open_hi[i] = !std::isfinite(rule.hi[i]);
        region.lo[i] = open_lo[i] ? std::min(-options.domain,
                                             open_hi[i] ? -options.domain : rule.hi[i] - options.domain)
                                  : rule.lo[i];
        region.hi[i] = open_hi[i] ? std::max(options.domain, region.lo[i] + options.domain)
                                  : rule.hi[i];
    }
    const auto tape = tape_for(s);
    SideSearch search(*tape, options, region);
    Bounds out;
    for (int axis = 0; axis < 3; ++axis) {
        for (int sign : {-1, 1}) {
            const bool open = sign > 0 ? open_hi[axis] : open_lo[axis];
            const auto side = search.search(axis, sign, open);
            if (!side) return Bounds::nothing();
            const double inf = std::numeric_limits<double>::infinity();
            const double v = open && side->reaches_end ? sign * inf : side->coordinate;
            (sign > 0 ? out.hi : out.lo)[axis] = v;
        }
    }
    return out;
}

}  // namespace imp
