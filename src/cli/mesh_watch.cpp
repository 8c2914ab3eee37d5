#include "cli/mesh_watch.hpp"

#include <iostream>

#include "cli/common.hpp"
#include "cli/file_watcher.hpp"
#include "cli/script_mesh_run.hpp"
#include "cli/stop_signal.hpp"

namespace imp::cli {

int watch_and_mesh(const std::string& path, const MeshRequest& request) {
    if (path == "-") {
        print_usage_error("--watch needs a script file, not standard input");
        return kExitUsage;
    }
    const int stop = stop_signal_fd();
    FileWatcher watcher;
    watcher.watch({path});   // before the first run, so that no change is missed
    while (true) {
        ScriptMeshRun run = run_script_mesh(path, request, false);
        watcher.watch(run.files);
        if (run.exit_code == kExitOk) std::cout << "wrote " << request.output << std::endl;
        std::cerr << "imp mesh: watching " << run.files.size() << (run.files.size() == 1 ? " file" : " files")
                  << " for changes (Ctrl-C stops)" << std::endl;
        if (watcher.wait(stop) == FileWatcher::Wake::stopped) return kExitOk;
    }
}

}  // namespace imp::cli
