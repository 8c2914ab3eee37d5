// FileWatcher on a scratch folder: what counts as a change of the watched files, and
// that a readable stop descriptor ends the wait.

#include "cli/file_watcher.hpp"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>

#include <gtest/gtest.h>

namespace imp::cli {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

class FileWatcherTest : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = fs::temp_directory_path() / ("imp-watch-" + std::to_string(std::random_device{}()));
        fs::create_directories(folder_);
        ASSERT_EQ(::pipe(stop_), 0);
    }
    void TearDown() override {
        ::close(stop_[0]);
        ::close(stop_[1]);
        fs::remove_all(folder_);
    }
    fs::path file(const std::string& name) const { return folder_ / name; }
    static void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }
    // Whether an event arrives for a watched file within a short time.
    bool changes_soon(FileWatcher& watcher) {
        for (int i = 0; i < 50; ++i) {
            if (watcher.changed_since()) return true;
            std::this_thread::sleep_for(10ms);
        }
        return false;
    }

    fs::path folder_;
    int stop_[2] = {-1, -1};
};

TEST_F(FileWatcherTest, WritingAWatchedFileIsAChange) {
    write(file("a.imp"), "1");
    FileWatcher watcher;
    watcher.watch({file("a.imp")});
    EXPECT_FALSE(watcher.changed_since());
    write(file("a.imp"), "2");
    EXPECT_EQ(watcher.wait(stop_[0], 20ms), FileWatcher::Wake::changed);
    EXPECT_FALSE(watcher.changed_since());   // the wait took the change
}

TEST_F(FileWatcherTest, RenamingANewFileOverAWatchedOneIsAChange) {
    write(file("a.imp"), "1");
    FileWatcher watcher;
    watcher.watch({file("a.imp")});
    write(file("a.imp.new"), "2");
    EXPECT_FALSE(changes_soon(watcher));   // another name in the folder
    fs::rename(file("a.imp.new"), file("a.imp"));
    EXPECT_TRUE(changes_soon(watcher));
}

TEST_F(FileWatcherTest, CreatingAMissingWatchedFileIsAChange) {
    FileWatcher watcher;
    watcher.watch({file("later.imp")});
    write(file("later.imp"), "1");
    EXPECT_TRUE(changes_soon(watcher));
}

TEST_F(FileWatcherTest, FilesNoLongerWatchedAreIgnored) {
    write(file("a.imp"), "1");
    write(file("b.imp"), "1");
    FileWatcher watcher;
    watcher.watch({file("a.imp"), file("b.imp")});
    watcher.watch({file("a.imp")});
    write(file("b.imp"), "2");
    EXPECT_FALSE(changes_soon(watcher));
}

TEST_F(FileWatcherTest, ABurstOfWritesIsOneChange) {
    write(file("a.imp"), "0");
    FileWatcher watcher;
    watcher.watch({file("a.imp")});
    std::thread writer([&] {
        for (int i = 1; i <= 5; ++i) {
            write(file("a.imp"), std::to_string(i));
            std::this_thread::sleep_for(20ms);
        }
    });
    // Quiet for a second: fifty times the writes' spacing, so that a loaded machine
    // that delays the writer still gives one burst.
    EXPECT_EQ(watcher.wait(stop_[0], 1000ms), FileWatcher::Wake::changed);
    writer.join();
    EXPECT_FALSE(changes_soon(watcher));   // the burst's later writes were waited out
}

TEST_F(FileWatcherTest, AReadableStopDescriptorEndsTheWait) {
    FileWatcher watcher;
    watcher.watch({file("a.imp")});
    ASSERT_EQ(::write(stop_[1], "x", 1), 1);
    EXPECT_EQ(watcher.wait(stop_[0]), FileWatcher::Wake::stopped);
}

}  // namespace
}  // namespace imp::cli
