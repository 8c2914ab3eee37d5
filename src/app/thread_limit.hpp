#pragma once
// `--threads N` for a whole job: while a ThreadLimit lives, no parallel algorithm in
// the process runs on more than N threads, so the stages that take no thread count of
// their own (the export's checks and bounds, the colour range) keep to it as well as
// the mesher does. N = 0 sets no limit.

#include <optional>

#include <tbb/global_control.h>

namespace imp {

class ThreadLimit {
public:
    explicit ThreadLimit(int threads) {
        if (threads > 0) control_.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    }

private:
    std::optional<tbb::global_control> control_;
};

}  // namespace imp
