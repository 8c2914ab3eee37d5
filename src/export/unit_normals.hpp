#pragma once
// A mesh's normals as the files hold them: unit length in float. Each vertex's own
// normal is made unit when a writer asks for it, so writing a mesh needs no copy of its
// normals. Only where some vertex has no usable normal (missing, zero or not finite)
// is a whole array made, with the area-weighted normal of its faces there.

#include <cstddef>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/mesh.hpp"

namespace imp {

// n normalised in double, rounded to float and normalised again in float, so that the
// stored floats themselves have unit length; nullopt where n is zero or not finite.
std::optional<glm::vec3> unit_in_float(glm::dvec3 n);

class UnitNormals {
public:
    // Checks every vertex, on all cores. The mesh must outlive this and keep its
    // normals, if any, one per position (prepare_surfaces checks that).
    explicit UnitNormals(const Mesh& mesh);

    glm::vec3 operator[](std::size_t v) const;
    // Whether some vertex took its faces' normal (and this holds an array of them all).
    bool repaired() const { return !repaired_.empty(); }

private:
    const Mesh* mesh_;
    std::vector<glm::vec3> repaired_;   // empty while every vertex has its own normal
};

}  // namespace imp
