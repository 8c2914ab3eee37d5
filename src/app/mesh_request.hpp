#pragma once
// The options of `imp mesh` (and of the REPL's `:mesh`, which parses the same ones):
// what to mesh, where, how finely, how to colour it and what to add beside it.

#include <atomic>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "base/memory_budget.hpp"
#include "app/script_inputs.hpp"
#include "export/export_file.hpp"
#include "export/surface_colors.hpp"
#include "field/shape.hpp"
#include "mesh/mesher.hpp"

namespace imp {

struct SliceRequest {
    int axis = 2;          // 0 x, 1 y, 2 z
    double value = 0.0;    // the plane is axis = value
};

struct MeshRequest {
    std::string output;
    std::string shape_name;                 // empty: the script's value
    int resolution = 128;                   // cells along the longest side
    double cell = 0.0;                      // cell size; overrides resolution when > 0
    std::optional<Bounds> bounds;           // --bounds
    SurfaceColoring coloring;
    bool unlit = false;
    bool compress = false;                  // --compress: quantized, meshopt-compressed .glb
    bool cap = false;
    MeshMethod method = MeshMethod::dual;   // --mesher
    // --tolerance: how far the mesh may stray where cells merge (world units); none:
    // kDefaultToleranceCells of a cell; 0: uniform cells.
    std::optional<double> tolerance;
    bool simplify = false;                  // --simplify: collapse edges within the tolerance too
    int threads = 0;                        // 0: all cores; at most the cores
    std::size_t max_memory = kDefaultMaxMemory;   // bytes the grid and mesh may take (--max-memory)
    bool stats = false;
    bool quiet = false;
    bool force = false;                     // replace a read-only output file
    std::optional<int> gradients;           // --gradients[=N]: lines at N vertices
    double gradient_scale = 1.0;
    std::optional<SliceRequest> slice;      // --slice AXIS=VALUE
    const std::atomic<bool>* cancel = nullptr;   // stops the meshing once true (the REPL's Ctrl-C)
    ScriptInputs script;                    // --allow-any-import and -D, for the script a command loads
    std::optional<FileFormat> format;       // --format, with -o - (standard output)
};

// The text options, kept as given so they can be checked after parsing with messages
// of imp's own.
struct MeshOptionText {
    std::string bounds, color = "mean", colormap = "coolwarm", range = "auto", slice, format, mesher = "dual";
    std::string gradients;   // "" when absent
};

// Declares every option of a mesh request on `app` (OUT as -o/--output; FILE is the
// caller's). `text` must outlive the parse.
void add_mesh_options(CLI::App& app, MeshRequest& request, MeshOptionText& text);

// Turns the text options into the request. Throws std::invalid_argument with a message
// for the user ("--bounds needs six numbers X0,Y0,Z0,X1,Y1,Z1, got 4").
void finish_mesh_request(MeshRequest& request, const MeshOptionText& text);

}  // namespace imp
