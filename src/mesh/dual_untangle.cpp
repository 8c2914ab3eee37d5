#include "mesh/dual_untangle.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <memory_resource>
#include <optional>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "mesh/key_table.hpp"
#include "mesh/refine.hpp"
#include "mesh/triangle_contact.hpp"

namespace imp {

namespace {

// Rounds of moving vertices back; each checks the triangles the last one moved.
constexpr int kRounds = 4;
// Triangles near the suspects are listed in blocks of this many cells, or larger, so
// that the suspects' span holds at most kMostBlocks.
constexpr double kBlockCells = 2.0;
constexpr std::size_t kMostBlocks = std::size_t(1) << 24;
// Newton steps from the mean onto the surface.
constexpr int kSettleSteps = 4;
constexpr std::uint32_t kGrain = 4096;
// Where a fitted vertex is: as fitted, moved to its mean and settled onto the surface,
// or (its triangles crossing still) at the mean itself.
constexpr std::uint8_t kFitted = 0, kSettled = 1, kAtMean = 2;

struct Box {
    glm::vec3 lo, hi;
};

bool touch(const Box& a, const Box& b) {
    return glm::all(glm::lessThanEqual(a.lo, b.hi)) && glm::all(glm::lessThanEqual(b.lo, a.hi));
}

struct Listed {
    std::uint32_t triangle;
    Box box;
};

// floor, for values in range of int: without SSE4.1, std::floor is a call.
int floor_int(double x) {
    const int i = static_cast<int>(x);
    return x < double(i) ? i - 1 : i;
}

void mark(std::vector<std::uint8_t>& flags, std::size_t i) {
    std::atomic_ref<std::uint8_t>(flags[i]).store(1, std::memory_order_relaxed);
}

class Untangler {
public:
    Untangler(Mesh& mesh, std::span<const FittedVertex> fitted, const TriangleGroups& groups, MeshField& field,
              double inset, double tolerance)
        : mesh_(mesh), fitted_(fitted), groups_(groups), grid_(groups.bricks.grid), field_(field), inset_(inset),
          tolerance_(tolerance), origin_(grid_.origin - glm::dvec3(2.0 * grid_.cell)),
          fitted_index_(fitted.size(), *std::pmr::get_default_resource()), moved_(fitted.size(), 0) {
        for (std::size_t k = 0; k < fitted.size(); ++k) fitted_index_.add(fitted[k].vertex, std::uint32_t(k));
    }

    UntangleReport run() {
        UntangleReport report;
        std::vector<std::uint8_t> flagged(mesh_.positions.size(), 0);
        std::vector<std::uint8_t> holding(pieces(), 0);
        for (const FittedVertex& f : fitted_) {
            flagged[f.vertex] = 1;
            mark_pieces_near(Box{mesh_.positions[f.vertex], mesh_.positions[f.vertex]}, holding);
        }
        suspect_.assign(triangle_count(), 0);
        for (int round = 0; round < kRounds; ++round) {
            const std::vector<std::uint32_t> suspects = triangles_with_corner(flagged, holding);
            if (suspects.empty()) break;
            ++report.rounds;
            list_around(suspects);
            std::size_t unmovable = 0;
            const std::vector<std::uint32_t> moving = vertices_to_move(suspects, unmovable);
            report.pairs_left = unmovable;
            if (moving.empty()) break;
            for (const std::uint32_t t : suspects)
                for (int c = 0; c < 3; ++c) flagged[corners(t)[c]] = 0;
            std::fill(holding.begin(), holding.end(), 0);
            for (const std::uint32_t v : moving) {
                report.vertices_moved += moved_[*fitted_index_.find(v)] == kFitted ? 1 : 0;
                move_back(v);
                flagged[v] = 1;
                mark_pieces_near(Box{mesh_.positions[v], mesh_.positions[v]}, holding);
            }
        }
        return report;
    }

private:
    std::size_t triangle_count() const { return mesh_.indices.size() / 3; }
    std::size_t pieces() const { return groups_.order.size(); }
    const std::uint32_t* corners(std::uint32_t t) const { return &mesh_.indices[3 * std::size_t(t)]; }

    // The vertex's entry in fitted_, while it has not moved.
    std::optional<std::uint32_t> fitted_of(std::uint32_t v) const {
        const std::optional<std::uint32_t> k = fitted_index_.find(v);
        if (!k || moved_[*k] == kAtMean) return std::nullopt;
        return k;
    }

    ContactTriangle triangle(std::uint32_t t) const {
        const std::uint32_t* c = corners(t);
        return contact_triangle({c[0], c[1], c[2]}, {mesh_.positions[c[0]], mesh_.positions[c[1]], mesh_.positions[c[2]]});
    }

    // A fold: the bricks repair their own (dual contouring's unfold); this reaches the
    // triangles across bricks too.
    bool folds(std::uint32_t t) const {
        const std::uint32_t* c = corners(t);
        return faces_against_normals(mesh_.positions[c[0]], mesh_.positions[c[1]], mesh_.positions[c[2]],
                                     mesh_.normals[c[0]], mesh_.normals[c[1]], mesh_.normals[c[2]]);
    }

    Box box_of(std::uint32_t t) const {
        const std::uint32_t* c = corners(t);
        const glm::vec3 a = mesh_.positions[c[0]], b = mesh_.positions[c[1]], d = mesh_.positions[c[2]];
        return {glm::min(glm::min(a, b), d), glm::max(glm::max(a, b), d)};
    }

    // Blocks of this round's listing, and their index within its span.
    glm::ivec3 block_of(glm::vec3 p) const {
        glm::ivec3 b;
        for (int a = 0; a < 3; ++a) b[a] = floor_int((double(p[a]) - origin_[a]) * per_block_);
        return b;
    }
    std::size_t index_in_span(glm::ivec3 b) const {
        const glm::ivec3 r = b - span_lo_;
        return std::size_t(r.x) + std::size_t(span_.x) * (std::size_t(r.y) + std::size_t(span_.y) * std::size_t(r.z));
    }
    // Calls visit(index) for the blocks of the span that the box reaches.
    template <class Visit>
    void for_each_block(const Box& box, Visit&& visit) const {
        const glm::ivec3 lo = glm::max(block_of(box.lo), span_lo_), hi = glm::min(block_of(box.hi), span_lo_ + span_ - 1);
        for (int z = lo.z; z <= hi.z; ++z)
            for (int y = lo.y; y <= hi.y; ++y)
                for (int x = lo.x; x <= hi.x; ++x) visit(index_in_span({x, y, z}));
    }

    glm::ivec3 brick_of(glm::vec3 p) const {
        const double side = double(groups_.bricks.side) * grid_.cell;
        glm::ivec3 b;
        for (int a = 0; a < 3; ++a)
            b[a] = std::clamp(floor_int((double(p[a]) - grid_.origin[a]) / side), 0, int(groups_.bricks.bricks[a] - 1));
        return b;
    }

    // The pieces whose triangles may reach into the box: those of the bricks within a
    // cell of it.
    void mark_pieces_near(const Box& box, std::vector<std::uint8_t>& out) const {
        const float reach = static_cast<float>(grid_.cell);
        const glm::ivec3 lo = brick_of(box.lo - reach), hi = brick_of(box.hi + reach);
        for (int z = lo.z; z <= hi.z; ++z)
            for (int y = lo.y; y <= hi.y; ++y)
                for (int x = lo.x; x <= hi.x; ++x) {
                    const std::uint64_t order = groups_.bricks.order_of({x, y, z});
                    const auto at = std::lower_bound(groups_.order.begin(), groups_.order.end(), order);
                    if (at != groups_.order.end() && *at == order) mark(out, std::size_t(at - groups_.order.begin()));
                }
    }

    // The triangle ranges of the marked pieces, own and across bricks, in kGrain chunks.
    std::vector<std::array<std::uint32_t, 2>> chunks_of(const std::vector<std::uint8_t>& marked) const {
        std::vector<std::array<std::uint32_t, 2>> ranges;
        for (const auto* starts : {&groups_.own, &groups_.across})
            for (std::size_t p = 0; p < pieces(); ++p) {
                if (!marked[p]) continue;
                for (std::uint32_t t = (*starts)[p]; t < (*starts)[p + 1]; t += kGrain)
                    ranges.push_back({t, std::min((*starts)[p + 1], t + kGrain)});
            }
        return ranges;
    }

    template <class Body>
    static void for_each_triangle_in(const std::vector<std::array<std::uint32_t, 2>>& chunks, const Body& body) {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks.size()), [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t c = r.begin(); c != r.end(); ++c)
                for (std::uint32_t t = chunks[c][0]; t < chunks[c][1]; ++t) body(c, t);
        });
    }

    // The triangles of the marked pieces with a flagged corner, in order.
    std::vector<std::uint32_t> triangles_with_corner(const std::vector<std::uint8_t>& flagged,
                                                     const std::vector<std::uint8_t>& marked) const {
        const auto chunks = chunks_of(marked);
        std::vector<std::vector<std::uint32_t>> found(chunks.size());
        for_each_triangle_in(chunks, [&](std::size_t chunk, std::uint32_t t) {
            const std::uint32_t* c = corners(t);
            if (flagged[c[0]] | flagged[c[1]] | flagged[c[2]]) found[chunk].push_back(t);
        });
        std::vector<std::uint32_t> out;
        for (const auto& list : found) out.insert(out.end(), list.begin(), list.end());
        std::sort(out.begin(), out.end());
        return out;
    }

    // Lists, by block, every triangle whose box reaches a block that a suspect's does:
    // a uniform grid over the suspects' span, counted, then filled.
    void list_around(const std::vector<std::uint32_t>& suspects) {
        // The span, in blocks of kBlockCells cells, then coarser while too many.
        per_block_ = 1.0 / (kBlockCells * grid_.cell);
        const Box span = tbb::parallel_reduce(
            tbb::blocked_range<std::size_t>(0, suspects.size(), 1024), Box{glm::vec3(INFINITY), glm::vec3(-INFINITY)},
            [&](const tbb::blocked_range<std::size_t>& r, Box b) {
                for (std::size_t i = r.begin(); i != r.end(); ++i) {
                    const Box s = box_of(suspects[i]);
                    b = {glm::min(b.lo, s.lo), glm::max(b.hi, s.hi)};
                }
                return b;
            },
            [](const Box& a, const Box& b) { return Box{glm::min(a.lo, b.lo), glm::max(a.hi, b.hi)}; });
        while (true) {
            span_lo_ = block_of(span.lo);
            span_ = block_of(span.hi) - span_lo_ + 1;
            const double volume = double(span_.x) * double(span_.y) * double(span_.z);
            if (volume <= double(kMostBlocks)) break;
            per_block_ /= std::max(1.01, std::cbrt(volume / double(kMostBlocks)));
        }
        // The suspects' blocks, a bit each, and their ranks among those set.
        const std::size_t blocks = std::size_t(span_.x) * std::size_t(span_.y) * std::size_t(span_.z);
        wanted_.assign(blocks / 64 + 1, 0);
        std::vector<std::uint8_t> near(pieces(), 0);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, suspects.size(), 256), [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                const Box box = box_of(suspects[i]);
                for_each_block(box, [&](std::size_t b) {
                    std::atomic_ref<std::uint64_t>(wanted_[b >> 6]).fetch_or(std::uint64_t(1) << (b & 63), std::memory_order_relaxed);
                });
                mark_pieces_near(box, near);
            }
        });
        rank_.resize(wanted_.size() + 1);
        rank_[0] = 0;
        for (std::size_t w = 0; w < wanted_.size(); ++w) rank_[w + 1] = rank_[w] + std::uint32_t(std::popcount(wanted_[w]));
        const std::size_t count = rank_.back();
        // Counted into first_[k + 1], summed into block k's end there, then filled from
        // the ends down, which leaves block k's start there: block k is listed_ from
        // first_[k + 1] to first_[k + 2]. The count keeps, by chunk, the triangles that
        // reach a wanted block, a few of all, and only those are filled in.
        const auto chunks = chunks_of(near);
        first_.assign(count + 2, 0);
        std::vector<std::vector<std::uint32_t>> reaching(chunks.size());
        for_each_triangle_in(chunks, [&](std::size_t chunk, std::uint32_t t) {
            bool reaches = false;
            for_each_block(box_of(t), [&](std::size_t b) {
                if (!wanted(b)) return;
                std::atomic_ref<std::uint32_t>(first_[rank_of(b) + 1]).fetch_add(1, std::memory_order_relaxed);
                reaches = true;
            });
            if (reaches) reaching[chunk].push_back(t);
        });
        for (std::size_t k = 1; k <= count; ++k) first_[k] += first_[k - 1];
        first_[count + 1] = first_[count];
        listed_.resize(first_.back());
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks.size()), [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t c = r.begin(); c != r.end(); ++c)
                for (const std::uint32_t t : reaching[c]) {
                    const Box box = box_of(t);
                    for_each_block(box, [&](std::size_t b) {
                        if (!wanted(b)) return;
                        const std::uint32_t end =
                            std::atomic_ref<std::uint32_t>(first_[rank_of(b) + 1]).fetch_sub(1, std::memory_order_relaxed);
                        listed_[end - 1] = {t, box};
                    });
                }
        });
    }

    bool wanted(std::size_t b) const { return wanted_[b >> 6] >> (b & 63) & 1; }
    std::uint32_t rank_of(std::size_t b) const {
        return rank_[b >> 6] + std::uint32_t(std::popcount(wanted_[b >> 6] & ((std::uint64_t(1) << (b & 63)) - 1)));
    }

    // The fitted vertices of every suspect triangle that folds or meets another
    // improperly, and of the triangle it meets; `unmovable` counts the pairs with none. Which pairs meet
    // does not depend on the order of a block's list.
    std::vector<std::uint32_t> vertices_to_move(const std::vector<std::uint32_t>& suspects, std::size_t& unmovable) {
        for (const std::uint32_t s : suspects) suspect_[s] = 1;
        struct Found {
            std::vector<std::uint32_t> vertices;
            std::size_t unmovable = 0;
        };
        tbb::enumerable_thread_specific<Found> local;
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, suspects.size(), 256),
                          [&](const tbb::blocked_range<std::size_t>& r) {
            Found& out = local.local();
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                const std::uint32_t s = suspects[i];
                const Box box = box_of(s);
                const ContactTriangle a = triangle(s);
                if (a.axis < 0) continue;
                if (folds(s))
                    for (const std::uint32_t v : a.v)
                        if (fitted_of(v)) out.vertices.push_back(v);
                for_each_block(box, [&](std::size_t b) {
                    const std::uint32_t k = rank_of(b);
                    for (std::uint32_t j = first_[k + 1]; j < first_[k + 2]; ++j) {
                        const Listed& t = listed_[j];
                        // Each pair once: in the block of the low corner of its boxes'
                        // overlap, and of two suspects, by the lower.
                        if (t.triangle == s || (suspect_[t.triangle] && t.triangle < s) || !touch(box, t.box)) continue;
                        if (index_in_span(block_of(glm::max(box.lo, t.box.lo))) != b) continue;
                        const ContactTriangle other = triangle(t.triangle);
                        if (other.axis < 0 || !improper_contact(a, other)) continue;
                        bool any = false;
                        for (const ContactTriangle* tri : {&a, &other})
                            for (const std::uint32_t v : tri->v)
                                if (fitted_of(v)) {
                                    out.vertices.push_back(v);
                                    any = true;
                                }
                        if (!any) ++out.unmovable;
                    }
                });
            }
        });
        for (const std::uint32_t s : suspects) suspect_[s] = 0;
        std::vector<std::uint32_t> vertices;
        for (const Found& f : local) {
            vertices.insert(vertices.end(), f.vertices.begin(), f.vertices.end());
            unmovable += f.unmovable;
        }
        std::sort(vertices.begin(), vertices.end());
        vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
        return vertices;
    }

    // Vertex v to its crossings' mean, then Newton steps onto the surface inside its
    // box; its normal is the gradient there. It is fitted no more.
    void move_back(std::uint32_t v) {
        const std::uint32_t k = *fitted_of(v);
        const FittedVertex& f = fitted_[k];
        const bool settle = moved_[k] == kFitted;
        moved_[k] = settle ? kSettled : kAtMean;
        glm::ivec3 cell;
        for (int a = 0; a < 3; ++a)
            cell[a] = std::clamp(floor_int((f.mean[a] - grid_.origin[a]) / grid_.cell), 0, int(grid_.cells[a] - 1));
        const glm::dvec3 cell_lo = grid_.point(cell.x, cell.y, cell.z);
        const glm::dvec3 cell_hi = grid_.point(cell.x + 1, cell.y + 1, cell.z + 1);
        const glm::dvec3 margin = inset_ * (cell_hi - cell_lo);
        const glm::dvec3 lo = cell_lo + margin, hi = cell_hi - margin;
        const SettledPoint p = settle_in_box(field_, f.mean, lo, hi, tolerance_, settle ? kSettleSteps : 1);
        const glm::dvec3 x = settle ? p.position : glm::clamp(f.mean, lo, hi);
        const glm::dvec3 normal = p.gradient;
        mesh_.positions[v] = glm::vec3(x);
        const double length = glm::length(normal);
        mesh_.normals[v] = std::isfinite(length) && length > 0.0 ? glm::vec3(normal / length) : glm::vec3(0.0f);
    }

    Mesh& mesh_;
    std::span<const FittedVertex> fitted_;
    const TriangleGroups& groups_;
    const Grid& grid_;
    MeshField& field_;
    double inset_;
    double tolerance_;
    glm::dvec3 origin_;   // of block 0, two cells below the grid's
    KeyTable<std::uint32_t> fitted_index_;   // vertex -> its entry in fitted_
    std::vector<std::uint8_t> moved_;        // per entry of fitted_: kFitted, kSettled or kAtMean
    // This round's listing: blocks of 1 / per_block_ over the span from span_lo_, a bit
    // in wanted_ for each a suspect reaches, and for the k-th of those its triangles
    // (list_around).
    double per_block_ = 1.0;
    glm::ivec3 span_lo_{0}, span_{1};
    std::vector<std::uint64_t> wanted_;
    std::vector<std::uint32_t> rank_;     // per word of wanted_: the bits set before it
    std::vector<std::uint32_t> first_;
    std::vector<Listed> listed_;
    std::vector<std::uint8_t> suspect_;   // per triangle, during a round
};

}  // namespace

UntangleReport untangle_fitted_vertices(Mesh& mesh, std::span<const FittedVertex> fitted, const TriangleGroups& groups,
                                        MeshField& field, double inset, double tolerance) {
    if (fitted.empty()) return {};
    return Untangler(mesh, fitted, groups, field, inset, tolerance).run();
}

}  // namespace imp
