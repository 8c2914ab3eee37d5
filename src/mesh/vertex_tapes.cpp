#include "mesh/vertex_tapes.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

namespace imp {

std::vector<VertexTapeRun> vertex_tape_runs(std::span<const BrickPiece* const> pieces,
                                            std::span<const std::uint32_t> first_new, std::size_t vertex_count,
                                            std::span<const SurfaceBrick> bricks, const Grid& grid,
                                            const Tape& whole_tape) {
    std::vector<VertexTapeRun> runs;
    std::size_t brick = 0;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
        // Snapping took some vertices off the end.
        const std::size_t end = std::min<std::size_t>(p + 1 < pieces.size() ? first_new[p + 1] : vertex_count,
                                                      vertex_count);
        if (end <= first_new[p]) continue;   // every vertex of the piece is an earlier one's
        while (brick + 1 < bricks.size() && bricks[brick].order < pieces[p]->order) ++brick;
        if (bricks.empty() || bricks[brick].order != pieces[p]->order) {
            // Every piece comes from a surface brick; were one not to, its vertices
            // would take the whole tape, which holds everywhere.
            const std::shared_ptr<const Tape> whole(std::shared_ptr<const Tape>(), &whole_tape);
            runs.push_back({first_new[p], whole, glm::dvec3(-INFINITY), glm::dvec3(INFINITY)});
            continue;
        }
        const SurfaceBrick& b = bricks[brick];
        const BrickRange& r = b.range;
        const auto [lo, hi] = padded_cell_box(
            grid, r.first, {r.first[0] + r.cells[0], r.first[1] + r.cells[1], r.first[2] + r.cells[2]});
        if (!runs.empty() && runs.back().tape == b.tape) {
            runs.back().lo = glm::min(runs.back().lo, lo);
            runs.back().hi = glm::max(runs.back().hi, hi);
        } else {
            runs.push_back({first_new[p], b.tape, lo, hi});
        }
    }
    return runs;
}

}  // namespace imp
