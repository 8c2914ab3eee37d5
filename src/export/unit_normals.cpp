#include "export/unit_normals.hpp"

#include <atomic>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "mesh/area_normals.hpp"

namespace imp {

namespace {

// Whether unit_in_float gives n a value, without making it: a finite float vector's
// length in double is finite, and positive unless it is zero. Without short-circuits,
// so that loops over a mesh's normals vectorise.
bool usable(glm::vec3 n) {
    return std::isfinite(n.x) & std::isfinite(n.y) & std::isfinite(n.z) & (n != glm::vec3(0.0f));
}

bool has_own_normal(const Mesh& mesh, std::size_t v) { return v < mesh.normals.size() && usable(mesh.normals[v]); }

// unit_in_float of an n known to be finite and not zero.
glm::vec3 unit_of_nonzero(glm::dvec3 n) {
    const glm::vec3 u(n / glm::length(n));
    return u / std::sqrt(glm::dot(u, u));
}

// The vertex's own normal, made unit; nullopt where it has none.
std::optional<glm::vec3> own_normal(const Mesh& mesh, std::size_t v) {
    if (!has_own_normal(mesh, v)) return std::nullopt;
    return unit_of_nonzero(glm::dvec3(mesh.normals[v]));
}

// What the mesh's own normals are, found in one pass on all cores.
struct OwnNormals {
    bool everywhere = true;   // every vertex has its own normal
    bool unit = true;         // ...and every one is unit_as_stored
};

// Each block in one loop with no exit or short-circuit, which vectorises.
OwnNormals survey_own_normals(const Mesh& mesh) {
    if (mesh.normals.size() < mesh.positions.size()) return {false, false};
    std::atomic<bool> everywhere{true}, unit{true};
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.positions.size(), 16384),
                      [&](const tbb::blocked_range<std::size_t>& block) {
                          if (!everywhere.load(std::memory_order_relaxed)) return;   // one missing is enough
                          bool own = true, all_unit = true;
                          for (std::size_t v = block.begin(); v != block.end(); ++v) {
                              own &= usable(mesh.normals[v]);
                              all_unit &= unit_as_stored(mesh.normals[v]);
                          }
                          if (!own) everywhere = false;
                          if (!all_unit) unit = false;
                      });
    return {everywhere, everywhere && unit};
}

}  // namespace

std::optional<glm::vec3> unit_in_float(glm::dvec3 n) {
    const double len = glm::length(n);
    if (!(len > 0.0) || !std::isfinite(len)) return std::nullopt;
    return unit_of_nonzero(n);
}

bool unit_as_stored(glm::vec3 n) {
    const glm::dvec3 d(n);
    // A non-finite component makes the dot product NaN or infinite, which fails the test.
    return std::abs(glm::dot(d, d) - 1.0) <= 0x1p-21;
}

UnitNormals::UnitNormals(const Mesh& mesh) : mesh_(&mesh) {
    const OwnNormals own = survey_own_normals(mesh);
    as_stored_ = own.unit;
    if (own.everywhere) return;
    const std::vector<glm::dvec3> fallback = area_normal_sums(mesh);
    repaired_.resize(mesh.positions.size());
    for (std::size_t v = 0; v < repaired_.size(); ++v) {
        std::optional<glm::vec3> n = own_normal(mesh, v);
        if (!n) n = unit_in_float(fallback[v]);
        repaired_[v] = n.value_or(glm::vec3(0.0f, 0.0f, 1.0f));   // an isolated vertex
    }
}

glm::vec3 UnitNormals::operator[](std::size_t v) const {
    if (as_stored_) return mesh_->normals[v];
    // Every vertex has its own normal unless repaired.
    return repaired_.empty() ? unit_of_nonzero(glm::dvec3(mesh_->normals[v])) : repaired_[v];
}

std::optional<std::span<const glm::vec3>> UnitNormals::as_stored() const {
    if (!as_stored_) return std::nullopt;
    return std::span<const glm::vec3>(mesh_->normals);
}

}  // namespace imp
