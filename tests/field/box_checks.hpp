#pragma once
// Test helper: a shape's box and growth rate keep their promise (shape.hpp): outside
// the box f >= 0, and f >= growth * (the distance to the box). Checked by sampling
// points around the box (around the origin along open sides), on the graph directly.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "field/shape.hpp"
#include "field_eval.hpp"

namespace imp::test {

inline double distance_to_box(const Bounds& b, glm::dvec3 p) {
    glm::dvec3 d(0.0);
    for (int i = 0; i < 3; ++i) d[i] = std::max({b.lo[i] - p[i], p[i] - b.hi[i], 0.0});
    return glm::length(d);
}

inline void expect_box_and_growth_hold(const Shape& s, const std::string& what, double margin = 3.0) {
    std::mt19937 rng(23);
    glm::dvec3 lo, hi;
    for (int i = 0; i < 3; ++i) {
        lo[i] = std::isfinite(s.bounds.lo[i]) ? s.bounds.lo[i] - margin : -6.0;
        hi[i] = std::isfinite(s.bounds.hi[i]) ? s.bounds.hi[i] + margin : 6.0;
    }
    int outside = 0;
    for (int n = 0; n < 20000 && outside < 4000; ++n) {
        glm::dvec3 p;
        for (int i = 0; i < 3; ++i) p[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
        const double d = distance_to_box(s.bounds, p);
        if (d == 0.0) continue;
        ++outside;
        const double f = field_at(s, p);
        ASSERT_GE(f, s.growth * d - 1e-9) << what << " at (" << p.x << ", " << p.y << ", " << p.z
                                          << "): f = " << f << ", growth " << s.growth << ", distance " << d;
    }
    EXPECT_GT(outside, 100) << what;
}

}  // namespace imp::test
