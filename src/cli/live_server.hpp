#pragma once
// The HTTP server of `imp view`: it serves the viewer's files from a fixed list made
// at start (a request names one of them exactly, or gets 404: no other file and no
// path outside them is reachable), the current mesh at /mesh.glb, and the preview's
// state as server-sent events at /events, pushed to every open page when it changes.
// The page posts new parameter settings to /parameters.

#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "export/encoders.hpp"

namespace httplib {
class Server;
}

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
    explicit LiveServer(ServedFiles files);
    ~LiveServer();
    LiveServer(const LiveServer&) = delete;
    LiveServer& operator=(const LiveServer&) = delete;

    // Binds host:port (0: a free port) and returns the port; throws std::runtime_error.
    int bind(const std::string& host, int port);
    // Serves on a thread of its own until stop().
    void start();
    void stop();

    void publish_mesh(EncodedBytes glb, std::string stage, int resolution);
    void publish_error(std::string error);
    void publish_busy(std::string busy);
    void publish_parameters(nlohmann::json parameters);
    // Set before start().
    void on_settings(SettingsHandler handler);

private:
    void publish(const std::function<void(PreviewState&)>& change);
    std::string state_event();   // the state as one event, under the lock

    ServedFiles files_;
    SettingsHandler on_settings_;
    std::unique_ptr<httplib::Server> server_;
    std::thread thread_;

    std::mutex mutex_;
    std::condition_variable changed_;
    std::uint64_t sequence_ = 1;   // grows with every change of state_
    bool stopping_ = false;
    PreviewState state_;
    std::shared_ptr<const EncodedBytes> glb_;
};

}  // namespace imp::cli
