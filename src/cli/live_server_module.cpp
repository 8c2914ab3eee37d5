#include "cli/live_server.hpp"

#include <dlfcn.h>

#include <stdexcept>
#include <system_error>
#include <vector>

namespace imp::cli {

namespace {

constexpr const char* kModuleName = "imp_live_server.so";

// Where the module may be: beside the program (the build folder), or in lib/imp of
// the prefix it is installed in.
std::vector<std::filesystem::path> module_candidates() {
    std::error_code ec;
    const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);
    const std::filesystem::path prefix = program.parent_path().parent_path();
    return {program.parent_path() / kModuleName, prefix / IMP_INSTALL_LIBDIR / "imp" / kModuleName};
}

}  // namespace

ServedFiles list_viewer_files(const std::filesystem::path& folder) {
    ServedFiles files;
    std::error_code ec;
    for (auto it = std::filesystem::recursive_directory_iterator(folder, ec);
         !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.starts_with(".")) {
            if (it->is_directory()) it.disable_recursion_pending();
            continue;
        }
        if (it->symlink_status().type() != std::filesystem::file_type::regular) continue;
        files["/" + it->path().lexically_relative(folder).generic_string()] = it->path();
    }
    if (auto index = files.find("/index.html"); index != files.end()) files["/"] = index->second;
    return files;
}

std::unique_ptr<LiveServer> load_live_server(ServedFiles files) {
    std::string why = "it is missing";
    for (const std::filesystem::path& path : module_candidates()) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(path, ec)) continue;
        // Never closed: the server and its threads live in it until the program ends.
        void* module = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!module) {
            why = ::dlerror();
            continue;
        }
        auto make = reinterpret_cast<MakeLiveServer>(::dlsym(module, kMakeLiveServer));
        if (!make) {
            why = path.string() + " has no " + kMakeLiveServer;
            continue;
        }
        return std::unique_ptr<LiveServer>(make(&files));
    }
    throw std::runtime_error(std::string("cannot load the preview's server (") + kModuleName + " beside the program or in lib/imp): " + why);
}

}  // namespace imp::cli
