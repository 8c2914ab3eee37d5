// The limits of `imp mesh`: a mesh whose estimated memory passes --max-memory is
// refused before any meshing, one that fits (a fine grid over a small surface) runs,
// and --threads above the cores is capped at them.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <tbb/info.h>

#include "app/mesh_job.hpp"
#include "app/mesh_request.hpp"
#include "field/primitives.hpp"

namespace imp::cli {
namespace {

namespace fs = std::filesystem;

MeshRequest parsed(std::vector<std::string> args) {
    CLI::App app;
    MeshRequest request;
    MeshOptionText text;
    add_mesh_options(app, request, text);
    args.insert(args.begin(), {"-o", "out.glb"});
    std::reverse(args.begin(), args.end());
    app.parse(args);
    finish_mesh_request(request, text);
    return request;
}

TEST(MeshLimits, ThreadsAboveTheCoresAreCappedAtThem) {
    EXPECT_EQ(parsed({"--threads", "100000"}).threads, tbb::info::default_concurrency());
    EXPECT_EQ(parsed({"--threads", "0"}).threads, 0);
    EXPECT_EQ(parsed({"--threads", "1"}).threads, 1);
}

TEST(MeshLimits, AFineResolutionIsRefusedUpFrontWithTheEstimate) {
    Shape sphere = make_sphere(std::make_shared<Graph>(), 1.0);
    MeshRequest request = parsed({"--resolution", "32768", "--quiet"});
    request.output = (fs::temp_directory_path() / ("imp_mesh_limits_" + std::to_string(::getpid()) + ".glb")).string();
    std::ostringstream out, err;
    EXPECT_EQ(run_mesh_job(sphere, request, out, err), 1);
    EXPECT_EQ(err.str().find("imp: error: the mesh would take about 1.35e+03 GB (a grid of 32772 x 32772 x 32772 "
                             "cells of 6.1e-05), more than --max-memory allows (2 GB)"),
              0u)
        << err.str();
    EXPECT_FALSE(fs::exists(request.output));
}

TEST(MeshLimits, TheLimitDecidesWhetherAResolutionRuns) {
    // At resolution 256 the estimate from the box's surface is about 83 MB.
    Shape sphere = make_sphere(std::make_shared<Graph>(), 1.0);
    MeshRequest request = parsed({"--resolution", "256", "--quiet", "--color", "none"});
    request.output = (fs::temp_directory_path() / ("imp_mesh_fits_" + std::to_string(::getpid()) + ".glb")).string();
    request.max_memory = 100000000;
    std::ostringstream out, err;
    EXPECT_EQ(run_mesh_job(sphere, request, out, err), 0) << err.str();
    request.max_memory = 10000000;
    EXPECT_EQ(run_mesh_job(sphere, request, out, err), 1);
    fs::remove(request.output);
}

}  // namespace
}  // namespace imp::cli
