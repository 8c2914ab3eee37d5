#include "mesh/corner_table.hpp"

#include <algorithm>
#include <span>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace imp {

int Fan::find(std::uint32_t v) const {
    for (int i = 0; i < size; ++i)
        if (at[i] == v) return i;
    return -1;
}

CornerTable::CornerTable(std::span<const std::uint32_t> indices, std::size_t vertex_count,
                         std::span<const std::uint32_t> elsewhere, std::pmr::memory_resource* memory)
    : vertex_(indices.size(), memory), opposite_(indices.size(), kNoCorner, memory),
      input_triangle_(indices.size() / 3, memory), some_corner_(vertex_count, kNoCorner, memory),
      valence_(vertex_count, 0, memory) {
    // Triangles in order of their first vertex, so that a fan's lie close together.
    const std::size_t triangles = indices.size() / 3;
    std::pmr::vector<std::uint32_t> place(vertex_count + 1, 0, memory);
    auto lowest = [&](std::size_t t) { return std::min({indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]}); };
    for (std::size_t t = 0; t < triangles; ++t) ++place[lowest(t) + 1];
    for (std::size_t v = 0; v < vertex_count; ++v) place[v + 1] += place[v];
    for (std::size_t t = 0; t < triangles; ++t) {
        const std::uint32_t to = place[lowest(t)]++;
        input_triangle_[to] = static_cast<std::uint32_t>(t);
        for (int c = 0; c < 3; ++c) vertex_[3 * std::size_t(to) + c] = indices[3 * t + c];
    }
    // Corners by vertex, in corner order.
    std::pmr::vector<std::uint32_t> first(vertex_count + 1, 0, memory);
    for (const std::uint32_t v : vertex_) ++first[v + 1];
    for (std::size_t v = 0; v < vertex_count; ++v) {
        valence_[v] = first[v + 1] + (elsewhere.empty() ? 0 : elsewhere[v]);
        first[v + 1] += first[v];
    }
    std::pmr::vector<std::uint32_t> at(first.begin(), first.end() - 1, memory), corners_of(vertex_.size(), memory);
    for (std::uint32_t c = 0; c < vertex_.size(); ++c) corners_of[at[vertex_[c]]++] = c;
    for (std::size_t v = 0; v < vertex_count; ++v)
        if (first[v] < first[v + 1]) some_corner_[v] = corners_of[first[v]];
    // Per vertex b, for locality: the corner previous(e) of each corner e at b faces
    // the edge b -> x, x = vertex(next(e)); across it lies the triangle (x, b, y), whose
    // corner f at b has vertex(previous(f)) = x, and whose corner next(f) faces x -> b.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vertex_count, 1024),
                      [&](const tbb::blocked_range<std::size_t>& r) {
        std::vector<std::uint32_t> ahead, behind;
        for (std::size_t b = r.begin(); b != r.end(); ++b) {
            const std::span<const std::uint32_t> around(corners_of.data() + first[b], first[b + 1] - first[b]);
            ahead.resize(around.size());
            behind.resize(around.size());
            for (std::size_t k = 0; k < around.size(); ++k) {
                ahead[k] = vertex_[next(around[k])];
                behind[k] = vertex_[previous(around[k])];
            }
            for (std::size_t k = 0; k < around.size(); ++k) {
                std::uint32_t found = kNoCorner;
                int matches = 0;
                for (std::size_t i = 0; i < around.size(); ++i) {
                    if (behind[i] != ahead[k]) continue;
                    found = next(around[i]);
                    ++matches;
                }
                if (matches == 1) opposite_[previous(around[k])] = found;
            }
        }
    });
}

bool CornerTable::fan(std::uint32_t v, Fan& out) const {
    const std::uint32_t start = some_corner_[v];
    if (start == kNoCorner || valence_[v] < 3 || valence_[v] > std::uint32_t(Fan::kMax)) return false;
    std::uint32_t c = start;
    int n = 0;
    do {
        if (n == Fan::kMax) return false;
        out.at[n] = vertex_[next(c)];
        out.corner[n] = c;
        ++n;
        // The triangle across the edge from v to previous(c) comes next.
        const std::uint32_t across = opposite_[next(c)];
        if (across == kNoCorner) return false;
        c = next(across);
    } while (c != start);
    out.size = n;
    // Fewer than all its triangles: v joins two or more fans.
    return std::uint32_t(n) == valence_[v];
}

void CornerTable::collapse(std::uint32_t u, const Fan& fan, int j) {
    const std::uint32_t v = fan.at[j];
    // The triangles (u, x, v) and (u, v, y) die; the pair across each from u's
    // side and from v's side become neighbours.
    for (const int i : {fan.previous(j), j}) {
        const std::uint32_t at_u = fan.corner[i];
        const std::uint32_t at_v = vertex_[next(at_u)] == v ? next(at_u) : previous(at_u);
        const std::uint32_t at_w = vertex_[next(at_u)] == v ? previous(at_u) : next(at_u);
        const std::uint32_t w = vertex_[at_w];
        const std::uint32_t v_side = opposite_[at_u], u_side = opposite_[at_v];
        opposite_[v_side] = u_side;
        opposite_[u_side] = v_side;
        // The v side's triangle keeps v and w.
        const std::uint32_t n = next(v_side), p = previous(v_side);
        some_corner_[w] = vertex_[n] == w ? n : p;
        some_corner_[v] = vertex_[n] == v ? n : p;
        --valence_[w];
    }
    for (int i = 0; i < fan.size; ++i) vertex_[fan.corner[i]] = v;
    for (const int i : {fan.previous(j), j}) vertex_[3 * (fan.corner[i] / 3)] = kDead;
    valence_[v] += std::uint32_t(fan.size) - 4;
    valence_[u] = 0;
    some_corner_[u] = kNoCorner;
}

}  // namespace imp
