#pragma once
// The field the mesher samples: a tape, optionally capped by a box. Capping meshes
// max(f, box(p)), where box is negative inside the box and positive outside it, so a
// shape cut by the box closes on the box's faces. One MeshField per thread (it owns
// its evaluators, each made on first use: sampling needs two of the four).

#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "field/shape.hpp"
#include "tape/evaluators.hpp"

namespace imp {

// A box's field: max over the axes of the distance outside each slab (negative
// inside). Exact distance on the faces, which is all capping needs.
double box_field(const Bounds& box, glm::dvec3 p);
Interval box_field_range(const Bounds& box, glm::dvec3 lo, glm::dvec3 hi);

class MeshField {
public:
    MeshField(const Tape& tape, std::optional<Bounds> cap);
    MeshField(const Tape&&, std::optional<Bounds>) = delete;

    // Values at many points, in float (structure of arrays).
    void values(const float* xs, const float* ys, const float* zs, float* out, std::size_t n);
    // Values and gradients at many points, in float (structure of arrays).
    void gradients(const float* xs, const float* ys, const float* zs, std::size_t n, float* value,
                   float* gx, float* gy, float* gz);
    // Value in double.
    double value(glm::dvec3 p);
    // Value and exact gradient, in double.
    Gradient gradient(glm::dvec3 p);

private:
    const Tape& tape_;
    std::optional<Bounds> cap_;
    std::optional<BatchEvaluator> batch_;
    std::optional<BatchGradientEvaluator> batch_gradient_;
    std::optional<PointEvaluator> point_;
    std::optional<GradientEvaluator> gradient_;
};

}  // namespace imp
