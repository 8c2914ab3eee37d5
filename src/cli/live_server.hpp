#pragma once
// The HTTP server of `imp view`: it serves the viewer's files from a fixed list made
// at start (a request names one of them exactly, or gets 404: no other file and no
// path outside them is reachable), the current mesh at /mesh.glb, and the preview's
// state as server-sent events at /events, pushed to every open page when it changes.
// The page posts new parameter settings to /parameters.
//
// The server is a module of its own (imp_live_server.so, beside the program or in
// lib/imp), loaded by `imp view` alone: cpp-httplib as Debian builds it brings
// OpenSSL, brotli and zlib, and loading those would slow the start of every other
// run of imp (docs/performance.md, "Starting the process"). The module sees imp only through this interface; the meshes
// it serves are made, shared and freed on imp's side.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "export/encoders.hpp"

namespace imp::cli {

// What the page shows: the last good mesh (its version counts meshes published),
// how it was made, what is being done now, and the error of the last run, if any.
struct PreviewState {
    std::uint64_t mesh_version = 0;   // 0: no mesh yet
    std::string stage;                // "coarse" or "full"
    int resolution = 0;               // cells along the longest side, 0 when --cell chose
    std::string busy;                 // "meshing (coarse)", "" when idle
    std::string error;                // the diagnostics as printed, without colour
    nlohmann::json parameters = nlohmann::json::array();   // as `imp params --json` lists them
};

// Takes the page's settings (parameter name -> imp source text); returns "" or why
// they were refused.
using SettingsHandler = std::function<std::string(const std::map<std::string, std::string>&)>;

// The page's files: URL path ("/viewer.js") -> file. "/" is index.html.
using ServedFiles = std::map<std::string, std::filesystem::path>;

// Every regular file under `folder` (not following links, no dotfiles).
ServedFiles list_viewer_files(const std::filesystem::path& folder);

class LiveServer {
public:
    virtual ~LiveServer() = default;

    // Binds host:port (0: a free port) and returns the port; throws std::runtime_error.
    virtual int bind(const std::string& host, int port) = 0;
    // Serves on a thread of its own until stop().
    virtual void start() = 0;
    virtual void stop() = 0;

    virtual void publish_mesh(std::shared_ptr<const EncodedBytes> glb, std::string stage, int resolution) = 0;
    virtual void publish_error(std::string error) = 0;
    virtual void publish_busy(std::string busy) = 0;
    virtual void publish_parameters(nlohmann::json parameters) = 0;
    // Set before start().
    virtual void on_settings(SettingsHandler handler) = 0;
};

// Loads the module and makes its server; throws std::runtime_error saying why the
// module could not be loaded.
std::unique_ptr<LiveServer> load_live_server(ServedFiles files);

// The module's one entry point, looked up by load_live_server.
using MakeLiveServer = LiveServer* (*)(ServedFiles* files);
inline constexpr const char* kMakeLiveServer = "imp_make_live_server";

}  // namespace imp::cli
