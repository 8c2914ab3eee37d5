// imp mesh FILE -o OUT: mesh the script's shape and export it, coloured by curvature.

#include <iostream>
#include <memory>

#include "base/stopwatch.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/limits.hpp"
#include "app/mesh_job.hpp"
#include "cli/mesh_watch.hpp"
#include "cli/script_shape.hpp"

namespace imp::cli {

namespace {

struct MeshCommand {
    std::string file;
    MeshRequest request;
    MeshOptionText text;
    bool watch = false;
};

}  // namespace

void add_mesh_command(CLI::App& app, CommandAction& action) {
    auto cmd = std::make_shared<MeshCommand>();
    CLI::App* mesh = app.add_subcommand("mesh", "Mesh a script's shape and export it, coloured by curvature");
    add_limit_options(*mesh);
    mesh->add_option("FILE", cmd->file, "The script (- reads standard input)")->required();
    add_mesh_options(*mesh, cmd->request, cmd->text);
    add_script_input_options(*mesh, cmd->request.script);
    mesh->add_flag("--watch", cmd->watch, "Write OUT again whenever the script or a file it imports changes");
    mesh->callback([&action, cmd] {
        action = [cmd] {
            try {
                finish_mesh_request(cmd->request, cmd->text);
                cmd->request.max_memory = default_eval_limits().max_memory;
            } catch (const std::invalid_argument& e) {
                print_usage_error(e.what());
                return kExitUsage;
            }
            if (cmd->watch) return watch_and_mesh(cmd->file, cmd->request);
            Stopwatch stopwatch;
            LoadedScript script = load_script(cmd->file, ErrorMode::StopAtFirst, cmd->request.script);
            if (script.exit_code != kExitOk) return script.exit_code;
            double parse_seconds = stopwatch.seconds();
            const ShapeChoice chosen = choose_shape(script, cmd->request);
            if (!chosen.shape) {
                print_usage_error(chosen.error);
                return chosen.exit_code;
            }
            // With -o -, standard output carries the file, so --stats goes to standard error.
            std::ostream& stats = cmd->request.output == "-" ? std::cerr : std::cout;
            exit_without_teardown(run_mesh_job(*chosen.shape, cmd->request, stats, std::cerr, parse_seconds));
        };
    });
}

}  // namespace imp::cli
