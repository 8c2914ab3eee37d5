#pragma once
// A mesh's normals as the files hold them: unit length in float. Where every vertex's
// own normal is unit already (the mesher's are), the files hold the mesh's array as it
// is; otherwise each vertex's own normal is made unit when a writer asks for it, so
// writing a mesh needs no copy of its normals. Only where some vertex has no usable
// normal (missing, zero or not finite) is a whole array made, with the area-weighted
// normal of its faces there.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/mesh.hpp"

namespace imp {

// n normalised in double, rounded to float and normalised again in float, so that the
// stored floats themselves have unit length; nullopt where n is zero or not finite.
std::optional<glm::vec3> unit_in_float(glm::dvec3 n);

// Whether n is unit as it is: finite, with n.n within 2^-21 (four float steps) of 1.
// A unit vector in double rounded to float is, so files may hold it unchanged.
bool unit_as_stored(glm::vec3 n);

class UnitNormals {
public:
    // Checks every vertex, on all cores. The mesh must outlive this and keep its
    // normals, if any, one per position (prepare_surfaces checks that).
    explicit UnitNormals(const Mesh& mesh);

    glm::vec3 operator[](std::size_t v) const;
    // Whether some vertex took its faces' normal (and this holds an array of them all).
    bool repaired() const { return !repaired_.empty(); }
    // The mesh's own normals, where every one is unit_as_stored: then operator[] is
    // the mesh's normal itself, and a writer may send this array as it is.
    std::optional<std::span<const glm::vec3>> as_stored() const;

private:
    const Mesh* mesh_;
    bool as_stored_ = false;            // every vertex's own normal is unit_as_stored
    std::vector<glm::vec3> repaired_;   // empty while every vertex has its own normal
};

}  // namespace imp
