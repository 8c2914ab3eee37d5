#include "cli/script_mesh_run.hpp"

#include <iostream>
#include <sstream>

#include "cli/common.hpp"
#include "app/mesh_job.hpp"
#include "cli/parameters_json.hpp"
#include "cli/script_shape.hpp"

namespace imp::cli {

ScriptMeshRun run_script_mesh(const std::string& path, const MeshRequest& request, bool in_memory) {
    ScriptMeshRun run;
    run.files.push_back(path);
    LoadedScript script = load_script(path, ErrorMode::StopAtFirst, request.script, nullptr, &run.errors);
    const auto& imported = script.interpreter->imported_paths();
    run.files.insert(run.files.end(), imported.begin(), imported.end());
    run.exit_code = script.exit_code;
    if (run.exit_code != kExitOk) return run;
    run.parameters = parameters_json(script.interpreter->parameters(), script.interpreter->sources())["parameters"];

    const ShapeChoice chosen = choose_shape(script, request);
    if (!chosen.shape) {
        print_usage_error(chosen.error);
        run.errors = "imp: error: " + chosen.error + "\n";
        run.exit_code = chosen.exit_code;
        return run;
    }
    std::ostringstream errors;
    run.exit_code = run_mesh_job(*chosen.shape, request, std::cout, errors, 0.0, in_memory ? &run.glb : nullptr);
    run.errors = errors.str();
    std::cout.flush();
    std::cerr << run.errors;
    return run;
}

}  // namespace imp::cli
