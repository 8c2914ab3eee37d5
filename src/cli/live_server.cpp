#include "cli/live_server.hpp"

#include <chrono>
#include <condition_variable>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>
#include <httplib.h>
#include <sys/socket.h>

namespace imp::cli {

namespace {

// How long an idle event stream waits before a comment line, which finds closed pages.
constexpr auto kKeepAlive = std::chrono::seconds(10);

std::string content_type(const std::filesystem::path& file) {
    const std::string ext = file.extension().string();
    if (ext == ".html") return "text/html; charset=utf-8";
    if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
    if (ext == ".css") return "text/css; charset=utf-8";
    if (ext == ".json") return "application/json";
    if (ext == ".md" || ext == ".txt") return "text/plain; charset=utf-8";
    return "application/octet-stream";
}

bool read_whole(const std::filesystem::path& file, std::string& text) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return false;
    std::ostringstream s;
    s << in.rdbuf();
    text = s.str();
    return true;
}

// The server, on cpp-httplib.
class HttpLiveServer final : public LiveServer {
public:
    explicit HttpLiveServer(ServedFiles files);
    ~HttpLiveServer() override;
    HttpLiveServer(const HttpLiveServer&) = delete;
    HttpLiveServer& operator=(const HttpLiveServer&) = delete;

    int bind(const std::string& host, int port) override;
    void start() override;
    void stop() override;
    void publish_mesh(std::shared_ptr<const EncodedBytes> glb, std::string stage, int resolution) override;
    void publish_error(std::string error) override;
    void publish_busy(std::string busy) override;
    void publish_parameters(nlohmann::json parameters) override;
    void on_settings(SettingsHandler handler) override;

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

HttpLiveServer::HttpLiveServer(ServedFiles files) : files_(std::move(files)), server_(std::make_unique<httplib::Server>()) {
    // httplib's default also sets SO_REUSEPORT, which would let a second server share a
    // port that is in use; a busy port must be an error instead.
    server_->set_socket_options([](socket_t sock) {
        int yes = 1;
        ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
    server_->Get("/events", [this](const httplib::Request&, httplib::Response& res) {
        res.set_header("Cache-Control", "no-store");
        auto sent = std::make_shared<std::uint64_t>(0);
        res.set_chunked_content_provider("text/event-stream", [this, sent](std::size_t, httplib::DataSink& sink) {
            std::unique_lock lock(mutex_);
            changed_.wait_for(lock, kKeepAlive, [&] { return stopping_ || sequence_ != *sent; });
            if (stopping_) {
                lock.unlock();
                sink.done();
                return true;
            }
            std::string event = sequence_ != *sent ? state_event() : std::string(": still here\n\n");
            *sent = sequence_;
            lock.unlock();
            return sink.write(event.data(), event.size());
        });
    });
    server_->Get("/mesh.glb", [this](const httplib::Request&, httplib::Response& res) {
        std::shared_ptr<const EncodedBytes> glb;
        {
            std::lock_guard lock(mutex_);
            glb = glb_;
        }
        res.set_header("Cache-Control", "no-store");
        if (!glb) {
            res.status = 404;
            res.set_content("no mesh yet", "text/plain; charset=utf-8");
            return;
        }
        res.set_content(glb->data(), glb->size(), "model/gltf-binary");
    });
    // New parameter settings from the page: a JSON object of NAME: imp source text.
    // Only JSON is taken, so that another site's page cannot post a form here (a JSON
    // post from elsewhere needs a CORS preflight, which this server never grants).
    server_->Post("/parameters", [this](const httplib::Request& req, httplib::Response& res) {
        res.set_header("Cache-Control", "no-store");
        std::string problem = "the settings must be JSON";
        if (req.get_header_value("Content-Type").starts_with("application/json")) {
            nlohmann::json body = nlohmann::json::parse(req.body, nullptr, false);
            std::map<std::string, std::string> settings;
            problem = body.is_object() ? "" : "the settings must be a JSON object of NAME: text";
            for (auto it = body.begin(); problem.empty() && it != body.end(); ++it) {
                if (!it.value().is_string()) problem = "the setting of `" + it.key() + "` must be a string of imp source";
                else settings[it.key()] = it.value().get<std::string>();
            }
            if (problem.empty()) problem = on_settings_ ? on_settings_(settings) : "this preview takes no settings";
        }
        res.status = problem.empty() ? 204 : 400;
        if (!problem.empty()) res.set_content(problem, "text/plain; charset=utf-8");
    });
    // Anything else must name one of the viewer's files exactly.
    server_->Get(".*", [this](const httplib::Request& req, httplib::Response& res) {
        auto file = files_.find(req.path);
        std::string body;
        if (file == files_.end() || !read_whole(file->second, body)) {
            res.status = 404;
            res.set_content("not found", "text/plain; charset=utf-8");
            return;
        }
        res.set_header("Cache-Control", "no-store");
        res.set_content(body, content_type(file->second).c_str());
    });
}

HttpLiveServer::~HttpLiveServer() {
    stop();
    if (thread_.joinable()) thread_.join();
}

int HttpLiveServer::bind(const std::string& host, int port) {
    const int bound = port == 0 ? server_->bind_to_any_port(host.c_str()) : (server_->bind_to_port(host.c_str(), port) ? port : -1);
    if (bound <= 0) throw std::runtime_error(fmt::format("cannot listen on {}:{}", host, port));
    return bound;
}

void HttpLiveServer::start() {
    thread_ = std::thread([this] { server_->listen_after_bind(); });
}

void HttpLiveServer::stop() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    changed_.notify_all();
    server_->stop();
}

std::string HttpLiveServer::state_event() {
    const PreviewState& s = state_;
    nlohmann::json state{{"mesh", s.mesh_version}, {"stage", s.stage},   {"resolution", s.resolution},
                         {"busy", s.busy},         {"error", s.error},   {"parameters", s.parameters}};
    return "event: state\ndata: " + state.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n\n";
}

void HttpLiveServer::publish(const std::function<void(PreviewState&)>& change) {
    {
        std::lock_guard lock(mutex_);
        change(state_);
        ++sequence_;
    }
    changed_.notify_all();
}

void HttpLiveServer::publish_mesh(std::shared_ptr<const EncodedBytes> glb, std::string stage, int resolution) {
    publish([&](PreviewState& s) {
        glb_ = std::move(glb);
        ++s.mesh_version;
        s.stage = std::move(stage);
        s.resolution = resolution;
        s.busy.clear();
        s.error.clear();
    });
}

void HttpLiveServer::publish_error(std::string error) {
    publish([&](PreviewState& s) {
        s.busy.clear();
        s.error = std::move(error);
    });
}

void HttpLiveServer::publish_parameters(nlohmann::json parameters) {
    publish([&](PreviewState& s) { s.parameters = std::move(parameters); });
}

void HttpLiveServer::on_settings(SettingsHandler handler) { on_settings_ = std::move(handler); }

void HttpLiveServer::publish_busy(std::string busy) {
    publish([&](PreviewState& s) { s.busy = std::move(busy); });
}

}  // namespace

}  // namespace imp::cli

extern "C" imp::cli::LiveServer* imp_make_live_server(imp::cli::ServedFiles* files) {
    return new imp::cli::HttpLiveServer(std::move(*files));
}
