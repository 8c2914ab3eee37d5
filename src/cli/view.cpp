// imp view FILE: a live preview in the browser. Serves the viewer on localhost, meshes
// the script (coarse first, then at the full resolution when nothing has changed
// meanwhile) and meshes it again whenever the script or a file it imports changes,
// pushing each mesh, or the error that stopped it, to the open pages.

#include <poll.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/limits.hpp"
#include "cli/file_watcher.hpp"
#include "cli/live_server.hpp"
#include "cli/script_mesh_run.hpp"
#include "cli/stop_signal.hpp"

namespace imp::cli {

namespace {

// The coarse stage meshes at a quarter of the resolution; below this many cells along
// the longest side it would show too little, and the full mesh comes at once.
constexpr int kSmallestCoarseResolution = 8;

struct ViewCommand {
    std::string file;
    MeshRequest request;
    MeshOptionText text;
    std::string host = "127.0.0.1";
    int port = 0;
};

// The viewer's folder: the installed one beside the program, else the source tree's.
std::filesystem::path viewer_folder() {
    std::error_code ec;
    const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);
    const std::filesystem::path candidates[] = {
        program.parent_path().parent_path() / "share/imp/viewer",
        IMP_SOURCE_VIEWER_DIR,
    };
    for (const auto& folder : candidates)
        if (std::filesystem::is_regular_file(folder / "index.html", ec)) return folder;
    return {};
}

// The coarse request, or none when the full one is already coarse enough.
std::optional<MeshRequest> coarse_request(const MeshRequest& full) {
    MeshRequest coarse = full;
    coarse.stats = false;
    if (full.cell > 0.0) {
        coarse.cell = full.cell * 4.0;
        return coarse;
    }
    if (full.resolution / 4 < kSmallestCoarseResolution) return std::nullopt;
    coarse.resolution = full.resolution / 4;
    return coarse;
}

int resolution_of(const MeshRequest& r) { return r.cell > 0.0 ? 0 : r.resolution; }

// The parameter settings the page gave last, which take the place of the command
// line's -D for the same names.
class PageSettings {
public:
    void replace(std::map<std::string, std::string> settings) {
        std::lock_guard lock(mutex_);
        settings_ = std::move(settings);
    }
    MeshRequest applied_to(MeshRequest request) const {
        std::lock_guard lock(mutex_);
        std::vector<std::string>& given = request.script.settings;
        std::erase_if(given, [&](const std::string& s) {
            auto setting = parse_parameter_setting(s);
            return setting && settings_.count(setting->name);
        });
        for (const auto& [name, text] : settings_) given.push_back(name + "=" + text);
        return request;
    }

private:
    mutable std::mutex mutex_;
    std::map<std::string, std::string> settings_;
};

// Meshes with `request` and shows the result; false when it failed.
bool mesh_stage(LiveServer& server, FileWatcher& watcher, const std::string& file, const MeshRequest& request,
                const char* stage) {
    server.publish_busy(fmt::format("meshing ({})", stage));
    ScriptMeshRun run = run_script_mesh(file, request, true);
    watcher.watch(run.files);
    if (run.parameters) server.publish_parameters(std::move(*run.parameters));
    if (run.exit_code != kExitOk) {
        server.publish_error(run.errors);
        return false;
    }
    if (watcher.changed_since()) return false;   // already stale: mesh the new text instead
    server.publish_mesh(std::make_shared<const EncodedBytes>(std::move(run.glb)), stage, resolution_of(request));
    std::cerr << "imp view: showing the " << stage << " mesh\n";
    return true;
}

int run_view(ViewCommand& cmd) {
    cmd.request.output = "preview.glb";
    try {
        finish_mesh_request(cmd.request, cmd.text);
    } catch (const std::invalid_argument& e) {
        print_usage_error(e.what());
        return kExitUsage;
    }
    if (cmd.file == "-") {
        print_usage_error("imp view needs a script file, not standard input");
        return kExitUsage;
    }
    const std::filesystem::path viewer = viewer_folder();
    if (viewer.empty()) {
        print_usage_error("cannot find the viewer's files (share/imp/viewer beside the program)");
        return kExitScriptError;
    }
    const int stop = stop_signal_fd();   // before anything runs that a signal should stop cleanly
    FileWatcher watcher;
    PageSettings page;
    std::unique_ptr<LiveServer> loaded;
    try {
        loaded = load_live_server(list_viewer_files(viewer));
    } catch (const std::runtime_error& e) {
        print_usage_error(e.what());
        return kExitScriptError;
    }
    LiveServer& server = *loaded;
    server.on_settings([&](const std::map<std::string, std::string>& settings) {
        page.replace(settings);
        watcher.poke();
        return std::string();
    });
    int port = 0;
    try {
        port = server.bind(cmd.host, cmd.port);
    } catch (const std::runtime_error& e) {
        print_usage_error(e.what());
        return kExitUsage;
    }
    const std::string shown_host = cmd.host.find(':') != std::string::npos ? "[" + cmd.host + "]" : cmd.host;
    std::cout << "http://" << shown_host << ":" << port << "/?live" << std::endl;
    std::cerr << "imp view: serving the preview of " << cmd.file << " (Ctrl-C stops)\n";
    server.start();

    // A signal stops the server and ends the program at once, even in the middle of
    // meshing: nothing is left to save.
    std::thread stopper([&server, stop] {
        pollfd p{stop, POLLIN, 0};
        while (::poll(&p, 1, -1) <= 0) {}
        server.stop();
        exit_without_teardown(kExitOk);
    });
    stopper.detach();

    watcher.watch({cmd.file});
    const std::optional<MeshRequest> coarse = coarse_request(cmd.request);
    while (true) {
        bool ok = coarse ? mesh_stage(server, watcher, cmd.file, page.applied_to(*coarse), "coarse") : true;
        if (ok && !watcher.changed_since()) mesh_stage(server, watcher, cmd.file, page.applied_to(cmd.request), "full");
        if (watcher.wait(stop) == FileWatcher::Wake::stopped) {
            while (true) std::this_thread::sleep_for(std::chrono::hours(1));   // the stopper ends the program
        }
    }
}

}  // namespace

void add_view_command(CLI::App& app, CommandAction& action) {
    auto cmd = std::make_shared<ViewCommand>();
    CLI::App* view = app.add_subcommand("view", "Preview a script's shape in the browser, meshed again on every change");
    view->add_option("FILE", cmd->file, "The script")->required();
    add_mesh_options(*view, cmd->request, cmd->text);
    add_script_input_options(*view, cmd->request.script);
    add_limit_options(*view);
    view->remove_option(view->get_option("--output"));   // the mesh goes to the page
    view->add_option("--port", cmd->port, "Port to serve on (0: any free port; the URL is printed)")
        ->capture_default_str()->check(CLI::Range(0, 65535));
    view->add_option("--host", cmd->host, "Address to listen on (only this machine by default)")->capture_default_str();
    view->callback([&action, cmd] { action = [cmd] { return run_view(*cmd); }; });
}

}  // namespace imp::cli
