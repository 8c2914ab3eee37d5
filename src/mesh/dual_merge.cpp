#include "mesh/dual_merge.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mesh/case_table.hpp"
#include "mesh/dual_cases.hpp"
#include "mesh/dual_contouring.hpp"
#include "mesh/mesh.hpp"

namespace imp {

namespace {

enum : std::uint8_t { kEmpty, kMerged, kStuck, kCandidate };

constexpr int kLevels = 4;        // blocks of up to 16 cells
constexpr int kSettleSteps = 4;   // Newton steps onto the surface for a block's vertex
constexpr std::uint32_t kNone = ~std::uint32_t{0};

using Block = MergeScratch::Block;
using Level = MergeScratch::Level;

// The polygon whose vertex polygon q's became.
std::uint32_t merged_into(const MergeScratch& scratch, std::uint32_t q) {
    while (scratch.parent[q] != q) q = scratch.parent[q];
    return q;
}

class Merger {
public:
    Merger(const MergeView& view, MeshField& field, double tolerance, double exact,
           std::pmr::vector<BrickVertex>& vertices, std::vector<std::uint32_t>& triangles, MergeScratch& s)
        : v_(view), field_(field), tolerance_(tolerance), exact_(exact), vertices_(vertices), triangles_(triangles),
          s_(s) {}

    std::size_t run() {
        const std::size_t polygons = v_.qef.size();
        s_.parent.resize(polygons);
        std::iota(s_.parent.begin(), s_.parent.end(), 0u);
        s_.merged.clear();
        classify_cells();
        for (int k = 1; k <= kLevels; ++k)
            if (block_count(k) == 0 || !merge_level(k)) break;
        // The top block of each merged vertex, once.
        std::vector<MergedVertex>& merged = s_.merged;
        s_.seen.assign(polygons, 0);
        std::size_t kept = merged.size();
        for (std::size_t i = merged.size(); i-- > 0;) {
            const MergedVertex m = merged[i];
            if (s_.parent[m.polygon] != m.polygon || s_.seen[m.polygon]) continue;
            s_.seen[m.polygon] = 1;
            merged[--kept] = m;
        }
        merged.erase(merged.begin(), merged.begin() + static_cast<std::ptrdiff_t>(kept));
        return evaluations_;
    }

private:
    // Blocks tile the brick less its outer layer of cells, so that every cell next to
    // a block is the brick's own: level-0 block b is local cell b + 1.
    std::int64_t blocks_along(int k, int a) const { return std::max<std::int64_t>(v_.cells[a] - 2, 0) >> k; }
    std::size_t block_count(int k) const {
        return static_cast<std::size_t>(blocks_along(k, 0) * blocks_along(k, 1) * blocks_along(k, 2));
    }
    std::array<std::int64_t, 3> block_at(int k, std::uint32_t index) const {
        const std::int64_t nx = blocks_along(k, 0), ny = blocks_along(k, 1), i = index;
        return {i % nx, i / nx % ny, i / (nx * ny)};
    }
    std::uint32_t block_index(int k, std::int64_t x, std::int64_t y, std::int64_t z) const {
        return static_cast<std::uint32_t>(x + blocks_along(k, 0) * (y + blocks_along(k, 1) * z));
    }
    // Child c (0..7, x fastest) of the level-k block at `at`, at level k - 1.
    std::uint32_t child_of(int k, const std::array<std::int64_t, 3>& at, int c) const {
        return block_index(k - 1, 2 * at[0] + (c & 1), 2 * at[1] + (c >> 1 & 1), 2 * at[2] + (c >> 2 & 1));
    }
    // The block at level k + 1 that holds block `index` of level k, or kNone where the
    // brick ends before a whole one.
    std::uint32_t parent_of(int k, std::uint32_t index) const {
        const auto b = block_at(k, index);
        for (int a = 0; a < 3; ++a)
            if (b[a] / 2 >= blocks_along(k + 1, a)) return kNone;
        return block_index(k + 1, b[0] / 2, b[1] / 2, b[2] / 2);
    }
    bool inside(std::int64_t i, std::int64_t j, std::int64_t k) const {
        const std::int64_t px = v_.cells[0] + 1, py = v_.cells[1] + 1;
        return v_.inside[static_cast<std::size_t>(i + px * (j + py * k))] != 0;
    }
    glm::dvec3 point(std::int64_t i, std::int64_t j, std::int64_t k) const {
        const auto& p = *v_.planes;
        return {p[0][static_cast<std::size_t>(i)], p[1][static_cast<std::size_t>(j)], p[2][static_cast<std::size_t>(k)]};
    }
    const DualCell& cell_at(std::int64_t x, std::int64_t y, std::int64_t z) const {
        return v_.cell[static_cast<std::size_t>(x + v_.cells[0] * (y + v_.cells[1] * z))];
    }
    std::uint32_t rep_of(int k, std::uint32_t index) const {
        const Level& l = s_.levels[static_cast<std::size_t>(k)];
        return k == 0 ? l.slot[index] : l.blocks[l.slot[index]].rep;
    }
    const Qef& qef_of(int k, std::uint32_t index) const {
        const Level& l = s_.levels[static_cast<std::size_t>(k)];
        return k == 0 ? v_.qef[l.slot[index]] : l.blocks[l.slot[index]].qef;
    }

    // Cells with one polygon and no ambiguous face may merge. (The grid's sides, where
    // the last cells may be thinner, are bricks' outer layers.)
    void classify_cells() {
        Level& l = s_.levels[0];
        l.state.assign(block_count(0), kEmpty);
        l.slot.resize(block_count(0));
        l.merged.clear();
        l.stuck.clear();
        for (const std::uint32_t c : v_.touched) {
            const std::int64_t nx = v_.cells[0], ny = v_.cells[1];
            const std::array<std::int64_t, 3> at{c % nx, c / nx % ny, c / (nx * ny)};
            bool in_domain = true;
            for (int a = 0; a < 3; ++a) in_domain = in_domain && at[a] >= 1 && at[a] - 1 < blocks_along(0, a);
            if (!in_domain) continue;
            const std::uint32_t b = block_index(0, at[0] - 1, at[1] - 1, at[2] - 1);
            const DualCell& cell = v_.cell[c];
            const DualCase& d = dual_cases()[cell.case_id];
            if (d.polygon_count != 1 || d.ambiguous_faces != 0) {
                l.state[b] = kStuck;
                l.stuck.push_back(b);
            } else {
                l.state[b] = kMerged;
                l.slot[b] = cell.first - v_.first_dual;
                l.merged.push_back(b);
            }
        }
    }

    // Gerstner and Pajarola's test: one polygon with no ambiguous face over the block's
    // corners, and no sign in the middle of an edge, a face or the block that none of
    // the corners around it has.
    bool topology_holds(std::int64_t x0, std::int64_t y0, std::int64_t z0, std::int64_t side) const {
        bool corner[8];
        std::uint8_t bits = 0;
        for (int c = 0; c < 8; ++c) {
            corner[c] = inside(x0 + side * (c & 1), y0 + side * (c >> 1 & 1), z0 + side * (c >> 2 & 1));
            bits = static_cast<std::uint8_t>(bits | (corner[c] ? 1 : 0) << c);
        }
        const DualCase& d = dual_cases()[bits];
        if (d.polygon_count != 1 || d.ambiguous_faces != 0) return false;
        const std::int64_t h = side / 2;
        auto at = [&](int dx, int dy, int dz) { return inside(x0 + h * dx, y0 + h * dy, z0 + h * dz); };
        // Offsets in half blocks: 0, 1 (the middle) or 2.
        for (int a = 0; a < 3; ++a)
            for (int c = 0; c < 8; ++c) {
                if (c >> a & 1) continue;
                int o[3] = {2 * (c & 1), 2 * (c >> 1 & 1), 2 * (c >> 2 & 1)};
                o[a] = 1;
                const bool mid = at(o[0], o[1], o[2]);
                if (mid != corner[c] && mid != corner[c | 1 << a]) return false;
            }
        for (int a = 0; a < 3; ++a)
            for (int side_bit = 0; side_bit < 2; ++side_bit) {
                int o[3] = {1, 1, 1};
                o[a] = 2 * side_bit;
                const bool mid = at(o[0], o[1], o[2]);
                bool matched = false;
                for (int c = 0; c < 8; ++c)
                    if ((c >> a & 1) == side_bit) matched = matched || corner[c] == mid;
                if (!matched) return false;
            }
        const bool middle = at(1, 1, 1);
        bool matched = false;
        for (bool c : corner) matched = matched || c == middle;
        return matched;
    }

    // Where the block's vertex goes, if its crossings' planes are one sheet's and every
    // one passes within the tolerance of it: on the surface.
    bool place(Block& b, std::int64_t x0, std::int64_t y0, std::int64_t z0, std::int64_t side) {
        const glm::dvec3 lo = point(x0, y0, z0), hi = point(x0 + side, y0 + side, z0 + side);
        const glm::dvec3 margin = kDualVertexInset * (hi - lo) / double(side);
        const glm::dvec3 box_lo = lo + margin, box_hi = hi - margin;
        const Qef::Solution fit = b.qef.solve(box_lo, box_hi, kQefRankTolerance);
        // Only smooth sheets merge: a vertex that stood for an edge or corner across a
        // block would lie near the crease rather than on it, where curvature is
        // singular, for few triangles saved.
        if (fit.rank != 1) return false;
        // The fit's error sums the planes' squared distances: where their mean is
        // above the tolerance's square, one distance is above the tolerance.
        if (fit.error > tolerance_ * tolerance_ * double(b.qef.count())) return false;
        glm::dvec3 x = fit.position;
        b.held = fit.held;
        // Both checks before the field: its evaluation in double is the dearest part.
        if (!planes_pass_near(x, x0, y0, z0, side) || !neighbours_pass_near(x0, y0, z0, side)) return false;
        Gradient at = field_.gradient(x);
        ++evaluations_;
        bool moved = false;
        for (int step = 0; step < kSettleSteps; ++step) {
            const double g2 = glm::dot(at.grad, at.grad);
            if (!(g2 > 0.0) || !std::isfinite(g2) || !std::isfinite(at.value)) return false;
            if (std::fabs(at.value) <= exact_ * std::sqrt(g2)) break;
            const glm::dvec3 next = glm::clamp(x - at.grad * (at.value / g2), box_lo, box_hi);
            if (next == x) break;
            x = next;
            moved = true;
            at = field_.gradient(x);
            ++evaluations_;
        }
        const double length = glm::length(at.grad);
        if (!(length > 0.0) || !std::isfinite(length)) return false;
        // The vertex sits on the surface, or as near as its box lets it (a surface in a
        // grid plane): its curvature is the surface's.
        if (!(std::fabs(at.value) <= std::max(exact_, 2.0 * margin.x) * length)) return false;
        if (moved && !planes_pass_near(x, x0, y0, z0, side)) return false;
        b.position = x;
        b.mean = glm::clamp(b.qef.mean(), box_lo, box_hi);
        b.normal = glm::vec3(at.grad / length);
        return true;
    }

    // Whether every crossing's plane in the block passes within the tolerance of x.
    bool planes_pass_near(glm::dvec3 x, std::int64_t x0, std::int64_t y0, std::int64_t z0, std::int64_t side) const {
        for (std::int64_t z = z0; z < z0 + side; ++z)
            for (std::int64_t y = y0; y < y0 + side; ++y)
                for (std::int64_t xx = x0; xx < x0 + side; ++xx) {
                    const DualCell& c = cell_at(xx, y, z);
                    if (c.case_id == 0) continue;
                    const std::uint32_t q = c.first - v_.first_dual;
                    for (std::uint32_t i = v_.crossings_of[q]; i < v_.crossings_of[q + 1]; ++i) {
                        const std::uint32_t id = v_.crossing_ids[i];
                        const glm::dvec3 n(vertices_[id].normal);
                        if (std::fabs(glm::dot(n, x - v_.crossing_positions[id])) > tolerance_) return false;
                    }
                }
        return true;
    }

    // Whether the vertices of the cells next to the block lie within the tolerance of
    // the planes of the crossings they share with it. A quad that loses a corner to the
    // block becomes a triangle, which cannot choose its diagonal as the quad did: its
    // corners must all lie near the plane of the crossing it stands for, as dual
    // contouring's argument for sharp features asks.
    bool neighbours_pass_near(std::int64_t x0, std::int64_t y0, std::int64_t z0, std::int64_t side) const {
        const auto& rings = edge_rings();
        const CubeFaces& faces = cube_faces();
        auto in_block = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
            return x >= x0 && x < x0 + side && y >= y0 && y < y0 + side && z >= z0 && z < z0 + side;
        };
        const std::int64_t last = side - 1;
        for (std::int64_t z = z0; z < z0 + side; ++z)
            for (std::int64_t y = y0; y < y0 + side; ++y) {
                // Only the block's outer cells have crossings shared with other cells.
                const bool rim = z == z0 || z == z0 + last || y == y0 || y == y0 + last;
                for (std::int64_t x = x0; x < x0 + side; x += rim || x == x0 + last ? 1 : last) {
                    const DualCell& c = cell_at(x, y, z);
                    if (c.case_id == 0) continue;
                    const std::uint32_t q = c.first - v_.first_dual;
                    for (std::uint32_t i = v_.crossings_of[q]; i < v_.crossings_of[q + 1]; ++i) {
                        const int edge = v_.crossing_edges[i];
                        const int corner = faces.low_corner[edge];
                        const std::int64_t px = x + (corner & 1), py = y + (corner >> 1 & 1), pz = z + (corner >> 2 & 1);
                        const EdgeRing& ring = rings[static_cast<std::size_t>(edge / 4)];
                        const std::uint32_t id = v_.crossing_ids[i];
                        const glm::dvec3 n(vertices_[id].normal), at = v_.crossing_positions[id];
                        for (int r = 0; r < 4; ++r) {
                            const std::int64_t cx = px + ring.offset[r][0], cy = py + ring.offset[r][1], cz = pz + ring.offset[r][2];
                            if (in_block(cx, cy, cz)) continue;
                            const DualCell& other = cell_at(cx, cy, cz);
                            const int polygon = dual_cases()[other.case_id].polygon_of[ring.edge[r]];
                            if (polygon < 0) return false;
                            const std::uint32_t vertex =
                                v_.first_dual + merged_into(s_, other.first - v_.first_dual + static_cast<std::uint32_t>(polygon));
                            if (std::fabs(glm::dot(n, glm::dvec3(vertices_[vertex].position) - at)) > tolerance_) return false;
                        }
                    }
                }
            }
        return true;
    }

    // Merges what it can at level k; false when nothing merged.
    bool merge_level(int k) {
        const Level& below = s_.levels[static_cast<std::size_t>(k - 1)];
        Level& here = s_.levels[static_cast<std::size_t>(k)];
        here.state.assign(block_count(k), kEmpty);
        here.slot.resize(block_count(k));
        here.blocks.clear();
        here.merged.clear();
        here.stuck.clear();
        for (const std::uint32_t b : below.stuck) {
            const std::uint32_t p = parent_of(k - 1, b);
            if (p == kNone || here.state[p] == kStuck) continue;
            here.state[p] = kStuck;
            here.stuck.push_back(p);
        }
        s_.tried.clear();
        for (const std::uint32_t b : below.merged) {
            const std::uint32_t p = parent_of(k - 1, b);
            if (p == kNone || here.state[p] != kEmpty) continue;
            here.state[p] = kCandidate;
            s_.tried.push_back(p);
        }
        if (s_.tried.empty()) return false;
        std::sort(s_.tried.begin(), s_.tried.end());
        const std::int64_t side = std::int64_t{1} << k;
        s_.candidates.clear();
        for (const std::uint32_t p : s_.tried) {
            const auto at = block_at(k, p);
            Block b;
            int children = 0;
            for (int c = 0; c < 8; ++c) {
                const std::uint32_t child = child_of(k, at, c);
                if (below.state[child] != kMerged) continue;
                if (children++ == 0) b.rep = rep_of(k - 1, child);
                b.qef.add(qef_of(k - 1, child));
            }
            // One child with surface is the block's surface: its vertex stands as it is.
            if (children == 1) {
                here.state[p] = kMerged;
                here.slot[p] = static_cast<std::uint32_t>(here.blocks.size());
                here.blocks.push_back(b);
                here.merged.push_back(p);
                continue;
            }
            const std::int64_t x0 = 1 + at[0] * side, y0 = 1 + at[1] * side, z0 = 1 + at[2] * side;
            if (!topology_holds(x0, y0, z0, side) || !place(b, x0, y0, z0, side)) {
                here.state[p] = kStuck;
                here.stuck.push_back(p);
                continue;
            }
            here.state[p] = kMerged;
            here.slot[p] = static_cast<std::uint32_t>(here.blocks.size());
            here.blocks.push_back(b);
            const std::uint32_t vertex = v_.first_dual + b.rep;
            s_.candidates.push_back({p, vertex, vertices_[vertex], false});
        }
        // Every block decided from the vertices as the level below left them.
        for (const auto& cand : s_.candidates) {
            const Block& b = here.blocks[here.slot[cand.block]];
            vertices_[cand.vertex] = {glm::vec3(b.position), b.normal};
        }
        s_.next.resize(vertices_.size());
        std::iota(s_.next.begin(), s_.next.end(), 0u);
        s_.moving.assign(vertices_.size(), 0);
        for (const auto& cand : s_.candidates) point_children(k, cand.block, true);
        // The triangles the candidates' fans are made of: those with a corner that
        // moves to a block's vertex, or is one.
        s_.nearby.clear();
        for (std::uint32_t t = 0; t + 2 < triangles_.size(); t += 3)
            if (s_.moving[triangles_[t]] | s_.moving[triangles_[t + 1]] | s_.moving[triangles_[t + 2]])
                s_.nearby.push_back(t);
        while (check_fans()) {
            for (auto& cand : s_.candidates) {
                if (!cand.failed || here.state[cand.block] != kMerged) continue;
                point_children(k, cand.block, false);
                vertices_[cand.vertex] = cand.before;
                here.state[cand.block] = kStuck;
                here.stuck.push_back(cand.block);
            }
        }
        // Commit: the children's vertices become the block's, and the triangles follow.
        for (const auto& cand : s_.candidates) {
            if (here.state[cand.block] != kMerged) continue;
            here.merged.push_back(cand.block);
            const Block& b = here.blocks[here.slot[cand.block]];
            s_.merged.push_back({b.rep, b.mean, b.held});
        }
        for (std::uint32_t q = 0; q < s_.parent.size(); ++q) {
            const std::uint32_t v = v_.first_dual + q;
            if (s_.next[v] != v) s_.parent[q] = s_.next[v] - v_.first_dual;
        }
        std::size_t kept = 0;
        for (std::size_t t = 0; t + 2 < triangles_.size(); t += 3) {
            const std::uint32_t a = s_.next[triangles_[t]], b = s_.next[triangles_[t + 1]], c = s_.next[triangles_[t + 2]];
            if (a == b || b == c || a == c) continue;
            triangles_[kept++] = a;
            triangles_[kept++] = b;
            triangles_[kept++] = c;
        }
        triangles_.resize(kept);
        return !here.merged.empty();
    }

    // Points the vertices of block p's children at its vertex, or back at their own.
    void point_children(int k, std::uint32_t p, bool merge) {
        const Level& below = s_.levels[static_cast<std::size_t>(k - 1)];
        const Level& here = s_.levels[static_cast<std::size_t>(k)];
        const auto at = block_at(k, p);
        const std::uint32_t to = v_.first_dual + here.blocks[here.slot[p]].rep;
        for (int c = 0; c < 8; ++c) {
            const std::uint32_t child = child_of(k, at, c);
            if (below.state[child] != kMerged) continue;
            const std::uint32_t from = v_.first_dual + rep_of(k - 1, child);
            s_.next[from] = merge ? to : from;
            if (merge) s_.moving[from] = 1;
        }
    }

    // Marks the candidates whose triangles fold or whose fan is not one disc; true
    // when any newly failed.
    bool check_fans() {
        s_.candidate_of.assign(vertices_.size(), kNone);
        for (std::uint32_t c = 0; c < s_.candidates.size(); ++c)
            if (!s_.candidates[c].failed) s_.candidate_of[s_.candidates[c].vertex] = c;
        s_.spokes.clear();
        for (const std::uint32_t t : s_.nearby) {
            const std::uint32_t tri[3] = {s_.next[triangles_[t]], s_.next[triangles_[t + 1]], s_.next[triangles_[t + 2]]};
            if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
            const std::uint32_t owner[3] = {s_.candidate_of[tri[0]], s_.candidate_of[tri[1]], s_.candidate_of[tri[2]]};
            if (owner[0] == kNone && owner[1] == kNone && owner[2] == kNone) continue;
            const BrickVertex &a = vertices_[tri[0]], &b = vertices_[tri[1]], &c = vertices_[tri[2]];
            const bool folds = faces_against_normals(a.position, b.position, c.position, a.normal, b.normal, c.normal);
            for (int i = 0; i < 3; ++i)
                if (owner[i] != kNone) s_.spokes.push_back({owner[i], tri[(i + 1) % 3], tri[(i + 2) % 3], folds});
        }
        group_spokes();
        bool failed = false;
        std::size_t begin = 0;
        for (std::size_t c = 0; c < s_.candidates.size(); ++c) {
            const std::size_t end = s_.spoke_start[c];
            auto& cand = s_.candidates[c];
            // A vertex left without triangles would take its surface with it.
            if (!cand.failed && (begin == end || !fan_is_disc(begin, end))) {
                cand.failed = true;
                failed = true;
            }
            begin = end;
        }
        return failed;
    }

    // The spokes by candidate, each candidate's by the vertex they start at: counted
    // into place, then a few sorted in each.
    void group_spokes() {
        auto& start = s_.spoke_start;
        start.assign(s_.candidates.size() + 1, 0);
        for (const auto& sp : s_.spokes) ++start[sp.candidate + 1];
        for (std::size_t c = 0; c < s_.candidates.size(); ++c) start[c + 1] += start[c];
        s_.sorted_spokes.resize(s_.spokes.size());
        for (const auto& sp : s_.spokes) s_.sorted_spokes[start[sp.candidate]++] = sp;
        std::swap(s_.spokes, s_.sorted_spokes);
        std::size_t begin = 0;
        for (std::size_t c = 0; c < s_.candidates.size(); ++c) {
            const std::size_t end = start[c];
            std::sort(s_.spokes.begin() + static_cast<std::ptrdiff_t>(begin), s_.spokes.begin() + static_cast<std::ptrdiff_t>(end),
                      [](const auto& p, const auto& q) { return p.from < q.from; });
            begin = end;
        }
    }

    // The fan of a block's vertex, all of it inside the brick: one cycle of at least
    // three triangles, none folded, no two joining the same pair of neighbours.
    bool fan_is_disc(std::size_t begin, std::size_t end) {
        const auto* sp = s_.spokes.data();
        std::vector<std::uint32_t>& ends = s_.ends;
        ends.clear();
        for (std::size_t i = begin; i < end; ++i) {
            if (sp[i].folds) return false;
            if (i > begin && sp[i].from == sp[i - 1].from) return false;
            ends.push_back(sp[i].to);
        }
        std::sort(ends.begin(), ends.end());
        if (std::adjacent_find(ends.begin(), ends.end()) != ends.end()) return false;
        auto spoke_from = [&](std::uint32_t v) -> const MergeScratch::Spoke* {
            const auto* it = std::lower_bound(sp + begin, sp + end, v, [](const auto& s, std::uint32_t x) { return s.from < x; });
            return it != sp + end && it->from == v ? it : nullptr;
        };
        for (std::size_t i = begin; i < end; ++i) {
            const auto* back = spoke_from(sp[i].to);
            if (back && back->to == sp[i].from) return false;   // a fin: u-w and w-u
        }
        const std::size_t count = end - begin;
        if (count < 3) return false;
        std::size_t steps = 0;
        const MergeScratch::Spoke* at = sp + begin;
        do {
            at = spoke_from(at->to);
            if (!at) return false;
            ++steps;
        } while (at != sp + begin && steps <= count);
        return steps == count;
    }

    const MergeView& v_;
    MeshField& field_;
    double tolerance_, exact_;
    std::pmr::vector<BrickVertex>& vertices_;
    std::vector<std::uint32_t>& triangles_;
    MergeScratch& s_;
    std::size_t evaluations_ = 0;
};

}  // namespace

std::size_t merge_cells(const MergeView& view, MeshField& field, double tolerance, double exact,
                        std::pmr::vector<BrickVertex>& vertices, std::vector<std::uint32_t>& triangles,
                        MergeScratch& scratch) {
    return Merger(view, field, tolerance, exact, vertices, triangles, scratch).run();
}

}  // namespace imp
