// Streaming values made block by block: the sink sees exactly the values, in order,
// whatever the count against the block size; a failing sink's error comes through.

#include "export/value_stream.hpp"

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace imp {
namespace {

std::vector<float> streamed(std::size_t count) {
    std::string bytes;
    stream_values<float>(count, [](std::size_t i) { return static_cast<float>(i) * 0.5f; },
                         [&bytes](std::string_view piece) { bytes += piece; });
    std::vector<float> out(bytes.size() / sizeof(float));
    EXPECT_EQ(bytes.size(), count * sizeof(float));
    // memcpy may not be given the null data() of an empty vector, even for 0 bytes.
    if (!out.empty()) std::memcpy(out.data(), bytes.data(), out.size() * sizeof(float));
    return out;
}

TEST(ValueStream, TheSinkGetsEveryValueInOrder) {
    for (std::size_t count : {std::size_t{0}, std::size_t{1}, kStreamBlock - 1, kStreamBlock, kStreamBlock + 1,
                              3 * kStreamBlock + 5}) {
        const std::vector<float> got = streamed(count);
        ASSERT_EQ(got.size(), count);
        for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(got[i], static_cast<float>(i) * 0.5f) << count << " " << i;
    }
}

TEST(ValueStream, ASinkErrorComesThrough) {
    std::size_t pieces = 0;
    const ByteSink failing = [&pieces](std::string_view) {
        if (++pieces == 2) throw std::runtime_error("disk full");
    };
    EXPECT_THROW(stream_values<float>(3 * kStreamBlock, [](std::size_t i) { return static_cast<float>(i); }, failing),
                 std::runtime_error);
    EXPECT_EQ(pieces, 2u);
}

}  // namespace
}  // namespace imp
