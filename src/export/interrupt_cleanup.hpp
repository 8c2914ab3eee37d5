#pragma once
// While a temporary file is being written, SIGINT, SIGTERM and SIGHUP remove it
// before the process ends as the signal asks, and SIGXFSZ (the file size limit,
// `ulimit -f`) is ignored, so that the write fails with EFBIG and is reported
// instead of killing the process. One temporary at a time per process.

#include <filesystem>

namespace imp {

class InterruptCleanup {
public:
    // Registers `path` (before it is created: removing a file not yet there is harmless).
    explicit InterruptCleanup(const std::filesystem::path& path);
    ~InterruptCleanup();   // restores the signals' previous handling

    InterruptCleanup(const InterruptCleanup&) = delete;
    InterruptCleanup& operator=(const InterruptCleanup&) = delete;

    // The file is gone or has its final name: a signal no longer removes it.
    void release();
};

}  // namespace imp
