#pragma once
// The quadric error function of dual contouring: where in a cell a vertex best fits the
// surface's Hermite data, the points where the surface crosses the cell's edges and the
// exact normals there. Each crossing (p_i, n_i) asks for n_i . (x - p_i) = 0; the vertex
// minimises the sum of their squares.
//
// The solve is rank-revealing (Lindstrom; Schaefer, Ju and Warren): an eigendecomposition
// of the normals' 3x3 matrix A^T A, with directions whose eigenvalue is below a tolerance
// relative to the largest left out, and the solution taken nearest to the crossings'
// mean in those. One plane (a flat face) then puts the vertex on the plane above the
// mean, two (an edge) on the edge next to the mean, three (a corner) on the corner. A
// solution outside the cell gives way to the best point inside it, by the same error
// (an edge that leaves the cell puts the vertex where it leaves).

#include <cstddef>

#include <glm/glm.hpp>

namespace imp {

class Qef {
public:
    // One crossing: a point on the surface and the surface's normal there (any length;
    // it is normalised; a zero or non-finite one adds the point to the mean only).
    void add(glm::dvec3 point, glm::dvec3 normal);
    // The same for a normal of length 1 or 0 (the mesher's, already normalised).
    void add_unit(glm::dvec3 point, glm::dvec3 normal);
    // Another cell's crossings, as when cells merge.
    void add(const Qef& other);

    std::size_t count() const { return count_; }
    glm::dvec3 mean() const;
    // The sum of squared plane distances at x.
    double error_at(glm::dvec3 x) const;

    struct Solution {
        glm::dvec3 position{0.0};
        int rank = 0;         // 0 (no normals) to 3 (a corner): the planes the fit kept
        double error = 0.0;   // error_at(position)
        bool held = false;    // the fit fell outside the box, and this is the best point inside
    };
    // The best position inside the box [lo, hi]. Eigenvalues below
    // relative_tolerance times the largest count as zero.
    Solution solve(glm::dvec3 lo, glm::dvec3 hi, double relative_tolerance = 1e-6) const;
    // The best position anywhere, nearest `from` along the directions no plane fixes:
    // where a fit held in its cell meets the edge or corner it missed.
    Solution nearest(glm::dvec3 from, double relative_tolerance = 1e-6) const;
    // The direction no plane fixes where two are kept (along an edge): the
    // eigenvector of the smallest eigenvalue.
    glm::dvec3 free_direction(double relative_tolerance = 1e-6) const;

private:
    // The eigendecomposition of A^T A, ascending, and how many directions it keeps.
    struct Spectrum {
        glm::dvec3 vectors[3];
        double values[3] = {0.0, 0.0, 0.0};
        double largest = 0.0;
        int rank = 0;
    };
    Spectrum decompose(double relative_tolerance) const;
    glm::dvec3 unbounded_from(glm::dvec3 anchor, const Spectrum& spectrum) const;

    glm::dmat3 ata_{0.0};    // sum of n n^T
    glm::dvec3 atb_{0.0};    // sum of n (n . p)
    double btb_ = 0.0;       // sum of (n . p)^2
    glm::dvec3 point_sum_{0.0};
    glm::dvec3 normal_sum_{0.0};   // of the unit normals
    std::size_t count_ = 0;
};

}  // namespace imp
