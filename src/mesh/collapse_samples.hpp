#pragma once
// How far triangles stray from the surface, as the field says at points spread over
// them: a barycentric lattice whose divisions, an even number from 2 to 8, lie at most
// `spacing` apart while they can (so always the edges' midpoints), and the centroid.
// Corners lie on the surface, and of the edges only those asked for are measured (a
// collapse's new edges: the old ones were measured when they were made). At each
// point |f| / |grad f| is the deviation (for a distance, or nearly one, the distance
// to the surface), raised by the margin by which it may peak between the points: a
// quadratic's, or where a corner is on a sharp feature (the field may switch branches
// between points), a linear rise's. Inside a triangle the gradient must also face the
// triangle's way within 60 degrees, so that no triangle cuts across to another sheet.
//
// The field is evaluated in float batches, with the tape simplified for the region a
// triangle's chosen vertex came from (MeshResult::vertex_tapes) where the triangle
// lies in that region's box, and with the whole tape elsewhere. The triangles are
// measured in fixed chunks of groups, so the batches, and the answers, are the same on
// any thread count.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "field/shape.hpp"
#include "mesh/mesher.hpp"
#include "tape/tape.hpp"

namespace imp {

struct MeasuredTriangle {
    std::array<std::uint32_t, 3> corners{};   // counter-clockwise seen from outside
    std::uint8_t edges = 0;                   // bit k: measure the edge from corner k to k + 1
    std::uint32_t region = 0;                 // the vertex whose tape to use
    bool facing = true;                       // the gradient must face its way inside
    // A corner on a sharp feature: the deviation may kink between the points there.
    bool sharp = false;
};

struct SampleLimits {
    double spacing = 0.0;   // the largest gap between the points on a triangle
    std::optional<Bounds> cap;
};

class TriangleSampler {
public:
    // `runs` as MeshResult::vertex_tapes for the mesh's vertex_count vertices; empty:
    // the whole tape everywhere. The tapes must outlive the sampler.
    TriangleSampler(const Tape& whole, std::span<const VertexTapeRun> runs, std::size_t vertex_count,
                    const SampleLimits& limits);
    ~TriangleSampler();

    // The triangles of a group, appended to `out`.
    using TrianglesOf = std::function<void(std::size_t group, std::vector<MeasuredTriangle>& out)>;

    // worst[g] = the largest deviation over group g's triangles, or infinity where the
    // gradient turns from one or the field is undefined, for g < groups. Runs on TBB
    // in the caller's arena; returns the number of points evaluated.
    std::size_t measure(std::size_t groups, const TrianglesOf& triangles_of, std::span<const glm::vec3> positions,
                        std::span<float> worst) const;
    // The same, all on the calling thread.
    std::size_t measure_here(std::size_t groups, const TrianglesOf& triangles_of,
                             std::span<const glm::vec3> positions, std::span<float> worst) const;

private:
    // Groups [first, last), in the calling thread's buffers.
    std::size_t measure_chunk(std::size_t first, std::size_t last, const TrianglesOf& triangles_of,
                              std::span<const glm::vec3> positions, std::span<float> worst) const;

    const Tape& whole_;
    std::span<const VertexTapeRun> runs_;
    std::vector<std::uint32_t> run_of_;   // per vertex, an index into runs_
    SampleLimits limits_;
    // Per thread: buffers, and an evaluator for each tape it has used.
    struct Workspaces;
    std::unique_ptr<Workspaces> workspaces_;
};

}  // namespace imp
