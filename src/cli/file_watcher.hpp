#pragma once
// Waits for a set of files to change on disk (Linux inotify). It watches the files'
// folders rather than the files, because editors save by writing a new file and
// renaming it over the old one, which a watch on the old file would not see; events
// for other names in those folders are ignored. A burst of events (an editor's save,
// a checkout) is reported as one change once the folders have been quiet for a while.

#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace imp::cli {

class FileWatcher {
public:
    FileWatcher();
    ~FileWatcher();
    FileWatcher(const FileWatcher&) = delete;
    FileWatcher& operator=(const FileWatcher&) = delete;

    // Replaces the watched files. Missing files are watched too: creating one is a
    // change. A folder that cannot be watched is skipped.
    void watch(const std::vector<std::filesystem::path>& files);

    enum class Wake { changed, stopped };
    // Blocks until a watched file changes (then waits out the burst) or `stop_fd`
    // becomes readable.
    Wake wait(int stop_fd, std::chrono::milliseconds quiet = std::chrono::milliseconds(150));
    // Whether a change has arrived since the last wait (does not block).
    bool changed_since();
    // Counts as a change of the watched files, for wait() and changed_since() (imp
    // view: the page set new parameters). Safe to call from any thread.
    void poke();

private:
    bool read_events(bool& relevant);   // false when nothing was there to read

    int fd_ = -1;
    int poke_fd_ = -1;   // an eventfd
    std::map<int, std::filesystem::path> folders_;           // watch descriptor -> folder
    std::set<std::pair<std::filesystem::path, std::string>> names_;   // folder, file name
    bool pending_ = false;
};

}  // namespace imp::cli
