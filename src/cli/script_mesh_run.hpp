#pragma once
// One run of a script through to its mesh, for the commands that run it again on
// every change (imp view, imp mesh --watch): what went wrong, as printed, and which
// files the run read, to watch them.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/mesh_request.hpp"
#include "export/encoders.hpp"

namespace imp::cli {

struct ScriptMeshRun {
    int exit_code = 0;
    std::string errors;                        // as printed on standard error, when it failed
    std::vector<std::filesystem::path> files;  // the script and every file it asked to import
    EncodedBytes glb;                          // the mesh, when asked for in memory
    // The script's parameters as `imp params --json` lists them, once the script ran.
    std::optional<nlohmann::json> parameters;
};

// Runs the script at `path`, meshes its shape and writes request.output, or with
// `in_memory` encodes the mesh into `glb` instead. Errors are printed as `imp mesh`
// prints them, and kept.
ScriptMeshRun run_script_mesh(const std::string& path, const MeshRequest& request, bool in_memory);

}  // namespace imp::cli
