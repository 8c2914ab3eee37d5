#pragma once
// Internal to the writers: writing an array whose values are computed as it is written
// (a mesh's unit normals, linear colours, float curvature). The values are made a block
// at a time on all cores into one of two buffers; while one block goes to the sink, the
// next is made in the other. The whole array is never held: its memory would have to
// be fresh, and cleared and mapped before use, for values that are written once.

#include <algorithm>
#include <array>
#include <cstddef>
#include <string_view>
#include <type_traits>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include "export/atomic_file.hpp"

namespace imp {

inline constexpr std::size_t kStreamBlock = std::size_t{1} << 14;   // values per block

// Sends the bytes of values 0, 1, ..., count - 1 to `sink`, where make(first, n, out)
// writes values first, ..., first + n - 1 to out[0, n). `make` runs on several threads at
// once, so it may only read what it shares.
template <typename T, typename Make>
void stream_runs(std::size_t count, const Make& make_run, const ByteSink& sink) {
    static_assert(std::is_trivially_copyable_v<T>, "the values are written as their bytes");
    const std::size_t size = std::min(count, kStreamBlock);
    std::array<std::vector<T>, 2> blocks{std::vector<T>(size), std::vector<T>(size)};
    const auto make = [&](std::size_t first, std::vector<T>& block) {
        const std::size_t n = std::min(size, count - first);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 2048), [&](const tbb::blocked_range<std::size_t>& part) {
            make_run(first + part.begin(), part.size(), block.data() + part.begin());
        });
    };
    if (count == 0) return;
    make(0, blocks[0]);
    for (std::size_t first = 0, b = 0; first < count; first += size, b ^= 1) {
        tbb::task_group next;
        if (first + size < count) next.run([&, b] { make(first + size, blocks[b ^ 1]); });
        const std::size_t n = std::min(size, count - first);
        try {
            sink(std::string_view(reinterpret_cast<const char*>(blocks[b].data()), n * sizeof(T)));
        } catch (...) {
            next.wait();
            throw;
        }
        next.wait();
    }
}

// The same for value(0), value(1), ..., value(count - 1), one at a time.
template <typename T, typename Value>
void stream_values(std::size_t count, const Value& value, const ByteSink& sink) {
    stream_runs<T>(count, [&value](std::size_t first, std::size_t n, T* out) {
        for (std::size_t i = 0; i < n; ++i) out[i] = value(first + i);
    }, sink);
}

}  // namespace imp
