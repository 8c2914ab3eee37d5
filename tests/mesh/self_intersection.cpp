#include "self_intersection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "mesh/triangle_contact.hpp"

namespace imp::test {
namespace {

// A uniform grid of cells about the size of an average triangle's box, each listing
// the triangles whose boxes reach into it. A pair of triangles is looked at in one
// cell only: the one holding the low corner of their boxes' overlap. It suits meshes
// whose triangles are alike in size and spread over their box, as a mesher's are; a
// few triangles far off or far larger crowd the rest into few cells, and it slows.
class Grid {
public:
    Grid(const std::vector<glm::vec3>& lo, const std::vector<glm::vec3>& hi) {
        glm::vec3 min = lo[0], max = hi[0];
        double mean_extent = 0.0;
        for (std::size_t t = 0; t < lo.size(); ++t) {
            min = glm::min(min, lo[t]);
            max = glm::max(max, hi[t]);
            const glm::vec3 e = hi[t] - lo[t];
            mean_extent += std::max({e.x, e.y, e.z});
        }
        mean_extent /= double(lo.size());
        origin_ = glm::dvec3(min);
        const glm::dvec3 extent = glm::dvec3(max) - origin_;
        // Enough cells for a few per triangle, and no more, however the mesh is spread.
        const double most_cells = 8.0 * double(lo.size()) + 64.0;
        double cell = mean_extent;
        const double cells = (extent.x / cell + 1.0) * (extent.y / cell + 1.0) * (extent.z / cell + 1.0);
        if (cells > most_cells) cell *= std::cbrt(cells / most_cells);
        inv_cell_ = 1.0 / cell;
        for (int k = 0; k < 3; ++k) dims_[k] = int(extent[k] * inv_cell_) + 1;

        first_.assign(cell_count() + 1, 0);
        for_each_cell(lo, hi, [&](std::size_t c, std::uint32_t) { ++first_[c + 1]; });
        for (std::size_t c = 0; c < cell_count(); ++c) first_[c + 1] += first_[c];
        items_.resize(first_.back());
        std::vector<std::size_t> fill(first_.begin(), first_.end() - 1);
        for_each_cell(lo, hi, [&](std::size_t c, std::uint32_t t) { items_[fill[c]++] = t; });
        low_cell_.reserve(lo.size());
        for (const glm::vec3& p : lo) low_cell_.push_back(cell_of(p));
    }

    std::size_t cell_count() const { return std::size_t(dims_.x) * dims_.y * dims_.z; }

    // Calls visit(t, u) for each pair of triangles listed together, once per pair.
    template <class Visit>
    void for_each_pair(Visit&& visit) const {
        for (std::size_t c = 0; c < cell_count(); ++c) {
            for (std::size_t i = first_[c]; i < first_[c + 1]; ++i) {
                for (std::size_t j = i + 1; j < first_[c + 1]; ++j) {
                    const std::uint32_t t = items_[i], u = items_[j];
                    if (linear(glm::max(low_cell_[t], low_cell_[u])) != c) continue;
                    if (!visit(t, u)) return;
                }
            }
        }
    }

private:
    // Monotonic in each coordinate, so a point inside a box falls in a cell the box reaches.
    glm::ivec3 cell_of(glm::vec3 p) const {
        glm::ivec3 c;
        for (int k = 0; k < 3; ++k)
            c[k] = std::clamp(int(std::floor((double(p[k]) - origin_[k]) * inv_cell_)), 0, dims_[k] - 1);
        return c;
    }

    std::size_t linear(glm::ivec3 c) const {
        return std::size_t(c.x) + std::size_t(dims_.x) * (std::size_t(c.y) + std::size_t(dims_.y) * std::size_t(c.z));
    }

    template <class Add>
    void for_each_cell(const std::vector<glm::vec3>& lo, const std::vector<glm::vec3>& hi, Add&& add) const {
        for (std::size_t t = 0; t < lo.size(); ++t) {
            const glm::ivec3 a = cell_of(lo[t]), b = cell_of(hi[t]);
            for (int z = a.z; z <= b.z; ++z)
                for (int y = a.y; y <= b.y; ++y)
                    for (int x = a.x; x <= b.x; ++x) add(linear({x, y, z}), std::uint32_t(t));
        }
    }

    glm::dvec3 origin_;
    double inv_cell_ = 1.0;
    glm::ivec3 dims_{1};
    std::vector<std::size_t> first_;
    std::vector<std::uint32_t> items_;
    std::vector<glm::ivec3> low_cell_;
};

bool boxes_touch(glm::vec3 lo_a, glm::vec3 hi_a, glm::vec3 lo_b, glm::vec3 hi_b) {
    return glm::all(glm::lessThanEqual(lo_a, hi_b)) && glm::all(glm::lessThanEqual(lo_b, hi_a));
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> self_intersections(const Mesh& mesh, std::size_t limit) {
    if (mesh.indices.size() % 3 != 0)
        throw std::invalid_argument("self_intersections: " + std::to_string(mesh.indices.size()) +
                                    " indices, not a multiple of 3");
    std::vector<std::pair<std::size_t, std::size_t>> found;
    std::vector<ContactTriangle> live;
    std::vector<std::size_t> live_index;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        ContactTriangle tri;
        for (int i = 0; i < 3; ++i) {
            tri.v[i] = mesh.indices[3 * t + i];
            if (tri.v[i] >= mesh.positions.size())
                throw std::invalid_argument("self_intersections: triangle " + std::to_string(t) + " uses vertex " +
                                            std::to_string(tri.v[i]) + " of " +
                                            std::to_string(mesh.positions.size()));
            tri.p[i] = mesh.positions[tri.v[i]];
            if (!std::isfinite(tri.p[i].x) || !std::isfinite(tri.p[i].y) || !std::isfinite(tri.p[i].z))
                throw std::invalid_argument("self_intersections: triangle " + std::to_string(t) + " has vertex " +
                                            std::to_string(tri.v[i]) + " at a position not finite");
        }
        tri = contact_triangle(tri.v, tri.p);
        if (tri.axis < 0) {
            if (found.size() < limit) found.emplace_back(t, t);
            continue;
        }
        live.push_back(tri);
        live_index.push_back(t);
    }
    if (live.empty() || found.size() >= limit) return found;

    std::vector<glm::vec3> lo, hi;
    lo.reserve(live.size());
    hi.reserve(live.size());
    for (const ContactTriangle& t : live) {
        lo.push_back(glm::min(glm::min(t.p[0], t.p[1]), t.p[2]));
        hi.push_back(glm::max(glm::max(t.p[0], t.p[1]), t.p[2]));
    }
    Grid(lo, hi).for_each_pair([&](std::uint32_t t, std::uint32_t u) {
        if (boxes_touch(lo[t], hi[t], lo[u], hi[u]) && improper_contact(live[t], live[u]))
            found.emplace_back(std::min(live_index[t], live_index[u]), std::max(live_index[t], live_index[u]));
        return found.size() < limit;
    });
    std::sort(found.begin(), found.end());
    return found;
}

}  // namespace imp::test
