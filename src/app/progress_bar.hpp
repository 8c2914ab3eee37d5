#pragma once
// A progress bar on standard error for long runs, drawn only on a terminal.

#include <mutex>
#include <string>

namespace imp {

class ProgressBar {
public:
    // Draws nothing unless `enabled` and standard error is a terminal.
    ProgressBar(std::string label, bool enabled);
    ~ProgressBar();
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    bool active() const { return active_; }
    // fraction in [0, 1]; redraws only when the shown percentage changes.
    void update(double fraction);
    // Clears the bar's line.
    void finish();

private:
    std::string label_;
    bool active_;
    int shown_ = -1;
    std::mutex mutex_;
};

}  // namespace imp
