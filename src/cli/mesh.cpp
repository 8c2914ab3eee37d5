// imp mesh FILE -o OUT: mesh the script's shape and export it, coloured by curvature.

#include <chrono>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/limits.hpp"
#include "cli/mesh_job.hpp"

namespace imp::cli {

namespace {

struct MeshCommand {
    std::string file;
    MeshRequest request;
    MeshOptionText text;
    bool allow_any_import = false;
};

// The shape to mesh: the binding --shape NAME, or the script's value. On failure,
// prints why and sets `exit_code` (a wrong --shape is misuse; a script whose value is
// no shape is the script's error).
const Shape* shape_to_mesh(const LoadedScript& script, const MeshRequest& request, int& exit_code) {
    exit_code = kExitUsage;
    const Interpreter& in = *script.interpreter;
    if (!request.shape_name.empty()) {
        const Value* v = in.lookup(script.result.module, request.shape_name);
        if (!v) {
            print_usage_error("the script has no binding `" + request.shape_name + "`");
            return nullptr;
        }
        if (!v->is_shape()) {
            print_usage_error("`" + request.shape_name + "` is a " + std::string(v->type_name()) +
                              ", not a shape");
            return nullptr;
        }
        return &v->as_shape();
    }
    exit_code = kExitScriptError;
    if (!script.result.value) {
        print_usage_error("the script has no value to mesh: end it with a shape expression, or "
                          "name one with --shape NAME");
        return nullptr;
    }
    if (!script.result.value->is_shape()) {
        print_usage_error("the script's value is a " + std::string(script.result.value->type_name()) +
                          ", not a shape");
        return nullptr;
    }
    return &script.result.value->as_shape();
}

}  // namespace

void add_mesh_command(CLI::App& app, CommandAction& action) {
    auto cmd = std::make_shared<MeshCommand>();
    CLI::App* mesh = app.add_subcommand("mesh", "Mesh a script's shape and export it, coloured by curvature");
    add_limit_options(*mesh);
    mesh->add_option("FILE", cmd->file, "The script (- reads standard input)")->required();
    add_mesh_options(*mesh, cmd->request, cmd->text);
    add_import_option(*mesh, cmd->allow_any_import);
    mesh->callback([&action, cmd] {
        action = [cmd] {
            try {
                finish_mesh_request(cmd->request, cmd->text);
                cmd->request.max_memory = default_eval_limits().max_memory;
            } catch (const std::invalid_argument& e) {
                print_usage_error(e.what());
                return kExitUsage;
            }
            auto start = std::chrono::steady_clock::now();
            LoadedScript script = load_script(cmd->file, ErrorMode::StopAtFirst, cmd->allow_any_import);
            if (script.exit_code != kExitOk) return script.exit_code;
            double parse_seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            int failure = kExitOk;
            const Shape* shape = shape_to_mesh(script, cmd->request, failure);
            if (!shape) return failure;
            exit_without_teardown(run_mesh_job(*shape, cmd->request, std::cout, std::cerr, parse_seconds));
        };
    });
}

}  // namespace imp::cli
