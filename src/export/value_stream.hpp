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

// Sends the bytes of value(0), value(1), ..., value(count - 1) to `sink`. `value` runs on
// several threads at once, so it may only read what it shares.
template <typename T, typename Value>
void stream_values(std::size_t count, const Value& value, const ByteSink& sink) {
    static_assert(std::is_trivially_copyable_v<T>, "the values are written as their bytes");
    const std::size_t size = std::min(count, kStreamBlock);
    std::array<std::vector<T>, 2> blocks{std::vector<T>(size), std::vector<T>(size)};
    const auto make = [&](std::size_t first, std::vector<T>& block) {
        const std::size_t n = std::min(size, count - first);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 2048), [&](const tbb::blocked_range<std::size_t>& part) {
            for (std::size_t i = part.begin(); i != part.end(); ++i) block[i] = value(first + i);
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

}  // namespace imp
