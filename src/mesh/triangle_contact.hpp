#pragma once
// Whether two triangles of a mesh touch where their shared vertices do not let them,
// decided exactly. The float corners are exact binary fractions, and every predicate
// is decided on them: a double evaluation with a bound on its rounding error, and
// integer arithmetic (GMP) where that bound leaves the sign in doubt.
//
//   const ContactTriangle a = contact_triangle({0, 1, 2}, {p0, p1, p2});
//   if (a.axis >= 0 && b.axis >= 0 && improper_contact(a, b)) ...

#include <array>
#include <cstdint>

#include <glm/glm.hpp>

namespace imp {

struct ContactTriangle {
    std::array<std::uint32_t, 3> v{};   // vertex indices
    std::array<glm::vec3, 3> p{};       // their positions
    // An axis whose dropping leaves a triangle of nonzero area; -1 where the corners
    // are collinear (or repeated), which improper_contact does not take.
    int axis = -1;
};

ContactTriangle contact_triangle(const std::array<std::uint32_t, 3>& vertices, const std::array<glm::vec3, 3>& corners);

// Whether closed triangles a and b (neither collinear) meet where their shared vertex
// indices do not allow it:
//   - sharing no vertex index: they must not meet at all, not even at a point;
//   - sharing one: they may meet only at that vertex;
//   - sharing two: they may meet only along that edge (coplanar and on the same side
//     of it, they overlap);
//   - sharing three: the same triangle twice, always improper.
bool improper_contact(const ContactTriangle& a, const ContactTriangle& b);

// The same decision by the exact case analysis alone, without the quick tests in
// double that improper_contact makes first (for checking them).
bool improper_contact_by_cases(const ContactTriangle& a, const ContactTriangle& b);

// The sign (+1, 0, -1) of det[b - a, c - a, d - a], exactly: +1 when d lies on the side
// of plane abc that sees a, b, c counter-clockwise.
int orientation(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d);

}  // namespace imp
