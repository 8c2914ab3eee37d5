#pragma once
// Curvature of the level set of f through a point, from exact second derivatives:
//   H = (|g|^2 trace(Hf) - g^T Hf g) / (2 |g|^3)     mean, = 1/2 div(grad f / |grad f|)
//   K = g^T adj(Hf) g / |g|^4                         Gaussian
//   k1, k2 = H +- sqrt(max(H^2 - K, 0))               principal, k1 >= k2
// with g = grad f and Hf its Hessian. These are invariant under f -> c f (c > 0), so
// they hold for quadrics and transformed fields, not only for distances. Convex
// surfaces have H > 0 (a sphere of radius r: H = 1/r, K = 1/r^2).

#include <optional>

#include <glm/glm.hpp>

#include "query/query_result.hpp"
#include "query/surface_feature.hpp"
#include "tape/evaluators.hpp"
#include "tape/tape.hpp"

namespace imp {

struct Curvatures {
    double mean = 0.0;
    double gauss = 0.0;
    double k1 = 0.0;   // the larger principal curvature
    double k2 = 0.0;
    // Where the point lies: on a crease the values are its sharper side's (creases.hpp).
    SurfaceFeature feature = SurfaceFeature::smooth;
};

// From a jet already evaluated at p (p only names the point in messages), as the
// level set of that jet has them: no crease rule. Undefined where the gradient
// vanishes or the derivatives are not finite.
QueryResult<Curvatures> curvatures_from_jet(const Jet& jet, glm::dvec3 p);
// The same values, without a message: nullopt where undefined.
std::optional<Curvatures> curvatures_from_jet(const Jet& jet);

enum class CurvatureKind { mean, gauss, max, min };   // H, K, k1, k2

// One of curvatures_from_jet's values, bit for bit, computing only what it needs (H
// needs no adjugate) and no message: nullopt where those are undefined. For many
// points at once, such as a mesh's vertices.
std::optional<double> curvature_from_jet(const Jet& jet, CurvatureKind kind);

// The curvatures at p: on a crease of the field (an edge or corner of CSG, within
// crease_tolerance(p)) its sharper side's, marked with the feature; elsewhere the
// level set's through p, as curvatures_from_jet gives them from the field's jet.
QueryResult<Curvatures> curvatures(const Tape& tape, glm::dvec3 p);

// The discrete mean curvature: 1/2 div(n) by central differences with step h, where
// n is the normalised central-difference gradient (so only values of f are used).
// Error O(h^2). Throws QueryError unless h > 0.
QueryResult<double> mean_curvature_discrete(const Tape& tape, glm::dvec3 p, double h);

// The adjugate (transposed cofactor matrix) of a 3x3 matrix: adj(A) A = det(A) I.
glm::dmat3 adjugate(const glm::dmat3& a);

}  // namespace imp
