#pragma once
// Helpers shared by the query tests.

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#define EXPECT_VEC_NEAR(actual, expected, tol)                 \
    do {                                                       \
        const glm::dvec3 a_ = (actual), e_ = (expected);       \
        EXPECT_NEAR(a_.x, e_.x, tol) << "x";                   \
        EXPECT_NEAR(a_.y, e_.y, tol) << "y";                   \
        EXPECT_NEAR(a_.z, e_.z, tol) << "z";                   \
    } while (0)
