#include "app/mesh_job.hpp"

#include "base/stopwatch.hpp"

#include <cmath>
#include <iostream>
#include <optional>
#include <ostream>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/mesh_copies.hpp"
#include "app/progress_bar.hpp"
#include "app/scene_extras.hpp"
#include "app/thread_limit.hpp"
#include "base/user_error.hpp"
#include "export/export_file.hpp"
#include "mesh/closest_pair.hpp"
#include "mesh/deviation.hpp"
#include "mesh/mesher.hpp"
#include "mesh/placed_copies.hpp"
#include "mesh/simplify.hpp"
#include "mesh/topology.hpp"
#include "color/vertex_curvature.hpp"
#include "query/tape_memo.hpp"
#include "query/tighten_bounds.hpp"
#include "source/utf8.hpp"

namespace imp {

namespace {

double longest_side(const Bounds& b) {
    glm::dvec3 d = b.hi - b.lo;
    return std::max({d.x, d.y, d.z});
}

// The memory meshing the box at this cell size would take, from the surface rather
// than the volume: pruning skips the cells the surface misses, so a fine grid over a
// small surface is cheap. The surface is taken to be about the box's own area (exact
// for a box, more than for a sphere), with a vertex per cell it crosses and two
// triangles per vertex.
double estimated_mesh_bytes(const MeshBox& where) {
    const glm::dvec3 d = where.box.hi - where.box.lo;
    const double area = 2.0 * (d.x * d.y + d.y * d.z + d.z * d.x);
    const double vertices = area / (where.cell * where.cell);
    return 2.0 * vertices * kMeshBytesPerTriangle;
}

void check_mesh_memory(const MeshBox& where, std::size_t max_memory) {
    const double bytes = estimated_mesh_bytes(where);
    if (bytes <= double(max_memory)) return;
    const glm::dvec3 d = where.box.hi - where.box.lo;
    throw std::invalid_argument(fmt::format(
        "the mesh would take about {:.3g} GB (a grid of {:.0f} x {:.0f} x {:.0f} cells of {:.3g}), more than "
        "--max-memory allows ({:.3g} GB); use a coarser --resolution or a larger --cell, or raise --max-memory",
        bytes / 1e9, std::ceil(d.x / where.cell), std::ceil(d.y / where.cell), std::ceil(d.z / where.cell),
        where.cell, double(max_memory) / 1e9));
}

// -o -: the whole file, once it is made, so that a failure to make it writes nothing.
// A failed write is reported, with exit status 1, where imp checks standard output
// before it ends (check_standard_output).
void write_to_standard_output(std::string_view bytes) {
    std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::cout.flush();
}

}  // namespace

MeshBox choose_mesh_box(const Shape& shape, const Tape& tape, const MeshRequest& request) {
    auto cell_for = [&](const Bounds& b) {
        return request.cell > 0.0 ? request.cell : longest_side(b) / request.resolution;
    };
    if (request.bounds) return {*request.bounds, cell_for(*request.bounds)};
    if (shape.meshing_box) return {*shape.meshing_box, cell_for(*shape.meshing_box)};

    Bounds b = tightened_bounds(tape, shape.bounds);
    if (b.is_empty())
        throw std::invalid_argument("nothing to mesh: the shape is empty (its field is positive everywhere)");
    if (!b.is_bounded())
        throw std::invalid_argument(fmt::format(
            "the shape is unbounded along {}: give --bounds X0,Y0,Z0,X1,Y1,Z1, or wrap it in "
            "bounded(s, [x0, y0, z0], [x1, y1, z1]) in the script",
            b.open_axes()));
    // A shape with no thickness along an axis still needs cells around it.
    double size = longest_side(b);
    if (!(size > 0.0)) size = 1.0;
    const double cell = request.cell > 0.0 ? request.cell : size / request.resolution;
    return {b.padded(2.0 * cell), cell};
}

int run_mesh_job(const Shape& shape, const MeshRequest& request, std::ostream& out,
                 std::ostream& err, double parse_seconds, EncodedBytes* glb) {
    try {
        const ThreadLimit limit(request.threads);
        Stopwatch stopwatch;
        // Its own tape: the mesh, its box, colours and extras are made from it.
        const Tape tape = compile_tape(shape);
        MeshBox where = choose_mesh_box(shape, tape, request);
        check_mesh_memory(where, request.max_memory);
        double compile_seconds = stopwatch.lap();

        ProgressBar bar("meshing", !request.quiet);
        MeshOptions options;
        options.box = where.box;
        options.cell_size = where.cell;
        options.threads = request.threads;
        options.max_memory = request.max_memory;
        options.cap = request.cap;
        options.method = request.method;
        // --stats measures the mesh's deviation on them, and --simplify samples the field on them.
        options.vertex_tapes = request.coloring.by != ColorBy::none || request.stats || request.simplify;
        options.cancel = request.cancel;
        const double tolerance = mesh_tolerance(request, where.cell);
        if (request.method == MeshMethod::dual) options.merge_tolerance = tolerance;
        if (bar.active()) options.progress = [&bar](double f) { bar.update(f); };
        // Copies apart are meshed once, on the first copy's tape and box at the whole
        // shape's cell size, unless that mesh strays out of the first copy's cell.
        const CopyPattern* pattern = placeable_copies(shape, request);
        std::optional<Tape> first_tape;
        std::optional<MeshResult> meshed;
        Bounds meshed_box = where.box;
        if (pattern) {
            first_tape.emplace(compile_tape(pattern->first));
            MeshRequest first_request = request;
            first_request.cell = where.cell;
            MeshOptions first = options;
            first.box = choose_mesh_box(pattern->first, *first_tape, first_request).box;
            meshed = mesh_tape(*first_tape, first);
            if (first_copy_stays_in_its_cell(meshed->mesh, *pattern, where.cell)) {
                meshed_box = first.box;
            } else {
                meshed.reset();
                pattern = nullptr;
            }
        }
        if (!meshed) meshed = mesh_tape(tape, options);
        MeshResult& result = *meshed;
        // The tape the mesh was made from: the first copy's where copies are placed.
        const Tape& meshed_tape = pattern ? *first_tape : tape;
        bar.finish();
        // Flat faces and edges always collapse across bricks; --simplify collapses
        // everywhere.
        SimplifyReport simplified;
        if (request.method == MeshMethod::dual && tolerance > 0.0) {
            SimplifyOptions simplify;
            simplify.flat_only = !request.simplify;
            simplify.tolerance = tolerance;
            simplify.cell = result.stats.cell_size;
            if (request.cap) simplify.cap = meshed_box;
            simplify.threads = request.threads;
            simplified = simplify_mesh(result.mesh, result.vertex_tapes, meshed_tape, simplify);
            result.stats.seconds_total += simplified.seconds;
        }
        // Checking the mesh costs passes over it: only for --stats, and outside the
        // timed phases. A copy strays as far as the first.
        std::string deviation;
        const double cell = result.stats.cell_size;
        if (request.stats) {
            const double strays = largest_deviation(result.mesh, meshed_tape, result.vertex_tapes,
                                                    request.cap ? std::optional<Bounds>(meshed_box) : std::nullopt);
            deviation = fmt::format("{:.3g} ({:.3g} of a cell)", strays, strays / cell);
        }

        stopwatch.lap();
        // With each vertex's kind (smooth, edge, corner, singular), marked in the file.
        VertexCurvatures curvature =
            vertex_curvatures_and_features_for(meshed_tape, result, request.coloring.by, request.threads);
        double colour_seconds = stopwatch.lap();
        double place_seconds = 0.0;
        if (pattern) {
            const std::size_t copies = pattern->placements.size();
            result.mesh = placed_copies(result.mesh, pattern->placements);
            curvature.values = repeated_per_copy(curvature.values, copies);
            curvature.features = repeated_per_copy(curvature.features, copies);
            result.vertex_tapes.clear();
            place_seconds = stopwatch.lap();
        }
        result.stats.triangles = result.mesh.triangle_count();
        result.stats.vertices = result.mesh.positions.size();

        std::string topology, closest, smallest;
        if (request.stats) {
            TopologyReport report = analyze_topology(result.mesh);
            topology = report.summary() + (report.signed_volume > 0.0 ? ", facing outwards" : ", facing inwards");
            const ClosestPair pair = closest_vertex_pair(result.mesh);
            closest = fmt::format("{:.3g} ({:.3g} of a cell)", pair.distance, pair.distance / cell);
            smallest = fmt::format("{:.3g} ({:.3g} of a cell's face)", report.smallest_triangle_area,
                                   report.smallest_triangle_area / (cell * cell));
        }

        stopwatch.lap();
        ExportScene scene;
        scene.unlit = request.unlit;
        scene.compress = request.compress;
        if (request.gradients)
            scene.lines.push_back(gradient_lines(tape, result.mesh, *request.gradients, request.gradient_scale));
        const std::size_t vertices = result.mesh.positions.size();
        const std::size_t triangles = result.mesh.triangle_count();
        scene.surfaces.push_back(
            colored_surface_with_features(std::move(result.mesh), std::move(curvature), request.coloring));
        if (request.slice) scene.surfaces.push_back(slice_plane(tape, where.box, *request.slice));
        colour_seconds += stopwatch.lap();

        stopwatch.lap();
        if (glb) *glb = encode_scene(scene, FileFormat::glb);
        else if (request.output == "-") write_to_standard_output(encode_scene(scene, *request.format));
        else write_scene(request.output, scene, {.replace_read_only = request.force});
        double write_seconds = stopwatch.lap();

        if (request.stats) {
            const MeshStats& s = result.stats;
            if (pattern)
                fmt::print(out, "copies         {} placed, apart: the grid below meshed the first\n",
                           pattern->placements.size());
            fmt::print(out, "grid           {} x {} x {} cells of {:.6g}\n", s.cells[0], s.cells[1], s.cells[2], s.cell_size);
            fmt::print(out, "grid points    {} evaluated ({} of {} bricks sampled)\n", s.grid_points_evaluated, s.bricks_sampled, s.bricks);
            if (s.tapes_simplified > 0)
                fmt::print(out, "tapes          {} simplified, shared by {} boxes\n", s.tapes_simplified,
                           s.tapes_simplified + s.tapes_reused);
            else
                fmt::print(out, "tapes          none simplified\n");
            fmt::print(out, "vertices       {}\n", vertices);
            fmt::print(out, "triangles      {}\n", triangles);
            fmt::print(out, "topology       {}\n", topology);
            fmt::print(out, "closest pair   {}\n", closest);
            fmt::print(out, "smallest area  {}\n", smallest);
            fmt::print(out, "deviation      {}\n", deviation);
            if (request.method == MeshMethod::cubes)
                fmt::print(out, "snapped        {} grid points ({} spread apart)\n", s.crowds_merged, s.crowds_spread);
            else {
                fmt::print(out, "merged         {} cells into {} vertices, within {:.3g} ({:.3g} of a cell)\n",
                           s.cells_merged, s.merged_vertices, tolerance, tolerance / s.cell_size);
                fmt::print(out, "seams          {} triangles between bricks\n", s.seam_triangles);
                fmt::print(out, "untangled      {} of {} fitted vertices back to their mean, {:.3f} s{}\n",
                           s.vertices_untangled, s.vertices_fitted, s.seconds_untangle,
                           s.crossings_left > 0 ? fmt::format(" ({} crossing pairs left)", s.crossings_left) : "");
                fmt::print(out, "collapsed      {} vertices {}, {:.3f} s\n", simplified.collapses,
                           request.simplify ? "everywhere" : "on flat faces and edges", simplified.seconds);
            }
            // Evaluate and extract overlap across bricks, so they are CPU seconds summed
            // over the threads; the meshing wall time is what they took together.
            fmt::print(out, "time parse     {:.3f} s\n", parse_seconds);
            fmt::print(out, "time compile   {:.3f} s\n", compile_seconds);
            fmt::print(out, "time evaluate  {:.3f} s cpu (interval pruning {:.3f}, grid points {:.3f})\n",
                       s.seconds_prune + s.seconds_evaluate, s.seconds_prune, s.seconds_evaluate);
            fmt::print(out, "time extract   {:.3f} s cpu (triangles {:.3f}, vertex refinement {:.3f}, weld {:.3f}, snap {:.3f})\n",
                       s.seconds_extract + s.seconds_refine + s.seconds_weld + s.seconds_snap, s.seconds_extract,
                       s.seconds_refine, s.seconds_weld, s.seconds_snap);
            fmt::print(out, "time mesh      {:.3f} s wall, {} threads\n", s.seconds_total,
                       request.threads == 0 ? std::string("all") : std::to_string(request.threads));
            fmt::print(out, "time colour    {:.3f} s\n", colour_seconds);
            if (pattern) fmt::print(out, "time place     {:.3f} s\n", place_seconds);
            fmt::print(out, "time write     {:.3f} s\n", write_seconds);
        }
        return 0;
    } catch (const MeshCancelled&) {
        err << "imp: meshing cancelled; nothing was written\n";
    } catch (const UserError& e) {
        err << "imp: error: " << escape_control_characters(e.what()) << '\n';
    } catch (const std::invalid_argument& e) {
        err << "imp: error: " << escape_control_characters(e.what()) << '\n';
    } catch (const std::length_error& e) {
        err << "imp: error: " << escape_control_characters(e.what()) << '\n';
    } catch (const std::bad_alloc&) {
        err << "imp: error: out of memory while meshing; try a coarser --resolution or --cell\n";
    }
    return 1;
}

}  // namespace imp
