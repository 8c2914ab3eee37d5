#include <gtest/gtest.h>

#include "source/suggest.hpp"

namespace imp {
namespace {

TEST(EditDistance, CountsEditsAndSwaps) {
    EXPECT_EQ(edit_distance("sphere", "sphere"), 0u);
    EXPECT_EQ(edit_distance("sphre", "sphere"), 1u);
    EXPECT_EQ(edit_distance("shpere", "sphere"), 1u);   // neighbours swapped
    EXPECT_EQ(edit_distance("", "abc"), 3u);
    EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

TEST(NearestName, SuggestsOnlyPlausibleTypos) {
    std::vector<std::string> names{"sphere", "box", "sqrt", "normalize"};
    EXPECT_EQ(nearest_name("sphre", names), "sphere");
    EXPECT_EQ(nearest_name("normalise", names), "normalize");
    EXPECT_EQ(nearest_name("Box", names), "box");
    EXPECT_EQ(nearest_name("banana", names), std::nullopt);
    EXPECT_EQ(nearest_name("sphere", {"sphere"}), std::nullopt);
    EXPECT_EQ(nearest_name("k", {"x", "y", "z"}), std::nullopt);
    EXPECT_EQ(nearest_name("X", {"x", "y", "z"}), "x");
    EXPECT_EQ(nearest_name("ab", {"ac"}), "ac");
}

}  // namespace
}  // namespace imp
