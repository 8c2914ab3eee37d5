#include "color/colormap.hpp"

#include <gtest/gtest.h>

#include "base/user_error.hpp"

namespace imp {
namespace {

void expect_color(glm::dvec3 got, glm::dvec3 want, double tol = 1e-12) {
    EXPECT_NEAR(got.r, want.r, tol);
    EXPECT_NEAR(got.g, want.g, tol);
    EXPECT_NEAR(got.b, want.b, tol);
}

TEST(Colormap, JetEndpointsAndMiddle) {
    expect_color(colormap_srgb(Colormap::jet, 0.0), {0.0, 0.0, 0.5});
    expect_color(colormap_srgb(Colormap::jet, 0.5), {0.5, 1.0, 0.5});
    expect_color(colormap_srgb(Colormap::jet, 1.0), {0.5, 0.0, 0.0});
    expect_color(colormap_srgb(Colormap::jet, 0.375), {0.0, 1.0, 1.0});   // cyan
}

TEST(Colormap, HsvSweepsRedToMagenta) {
    expect_color(colormap_srgb(Colormap::hsv, 0.0), {1.0, 0.0, 0.0});
    expect_color(colormap_srgb(Colormap::hsv, 0.2), {1.0, 1.0, 0.0});   // yellow at 60 degrees
    expect_color(colormap_srgb(Colormap::hsv, 0.4), {0.0, 1.0, 0.0});
    expect_color(colormap_srgb(Colormap::hsv, 0.6), {0.0, 1.0, 1.0});
    expect_color(colormap_srgb(Colormap::hsv, 0.8), {0.0, 0.0, 1.0});
    expect_color(colormap_srgb(Colormap::hsv, 1.0), {1.0, 0.0, 1.0});
    expect_color(colormap_srgb(Colormap::hsv, 0.1), {1.0, 0.5, 0.0});
}

TEST(Colormap, ViridisMatchesPublishedEndsAndMiddle) {
    expect_color(colormap_srgb(Colormap::viridis, 0.0), {0.267004, 0.004874, 0.329415});
    expect_color(colormap_srgb(Colormap::viridis, 1.0), {0.993248, 0.906157, 0.143936});
    // matplotlib's entries 127 and 128 straddle t = 0.5.
    expect_color(colormap_srgb(Colormap::viridis, 0.5), {0.128148, 0.565107, 0.550893}, 1e-6);
}

TEST(Colormap, CoolwarmIsMorelandsMap) {
    expect_color(colormap_srgb(Colormap::coolwarm, 0.0), glm::dvec3(59, 76, 192) / 255.0);
    expect_color(colormap_srgb(Colormap::coolwarm, 0.5), glm::dvec3(221, 221, 221) / 255.0);
    expect_color(colormap_srgb(Colormap::coolwarm, 1.0), glm::dvec3(180, 4, 38) / 255.0);
    // Halfway between two samples is their mean.
    expect_color(colormap_srgb(Colormap::coolwarm, 1.0 / 64.0), glm::dvec3(63.5, 83, 198) / 255.0);
}

TEST(Colormap, GrayIsTheIdentity) {
    expect_color(colormap_srgb(Colormap::gray, 0.25), glm::dvec3(0.25));
}

TEST(Colormap, OutOfRangeIsClamped) {
    for (Colormap map : {Colormap::jet, Colormap::hsv, Colormap::viridis, Colormap::coolwarm, Colormap::gray}) {
        expect_color(colormap_srgb(map, -3.0), colormap_srgb(map, 0.0));
        expect_color(colormap_srgb(map, 7.0), colormap_srgb(map, 1.0));
        expect_color(colormap_srgb(map, std::nan("")), colormap_srgb(map, 0.0));
    }
}

TEST(Colormap, EveryMapStaysInTheUnitCube) {
    for (Colormap map : {Colormap::jet, Colormap::hsv, Colormap::viridis, Colormap::coolwarm, Colormap::gray}) {
        for (int i = 0; i <= 1000; ++i) {
            const glm::dvec3 c = colormap_srgb(map, i / 1000.0);
            for (int k = 0; k < 3; ++k) {
                EXPECT_GE(c[k], 0.0);
                EXPECT_LE(c[k], 1.0);
            }
        }
    }
}

TEST(Colormap, SrgbToLinear) {
    EXPECT_EQ(srgb_to_linear(0.0), 0.0);
    EXPECT_DOUBLE_EQ(srgb_to_linear(1.0), 1.0);
    EXPECT_NEAR(srgb_to_linear(0.5), 0.214041140482232, 1e-12);
    EXPECT_NEAR(srgb_to_linear(0.04045), 0.04045 / 12.92, 1e-15);   // the linear toe
    EXPECT_NEAR(srgb_to_linear(0.2), 0.0331047665708850, 1e-12);
    expect_color(srgb_to_linear(glm::dvec3(221.0 / 255.0)), glm::dvec3(0.7230551289219693), 1e-12);
}

TEST(Colormap, ParsesNamesAndRejectsOthers) {
    EXPECT_EQ(parse_colormap("viridis"), Colormap::viridis);
    EXPECT_EQ(parse_colormap("grey"), Colormap::gray);
    for (Colormap map : {Colormap::jet, Colormap::hsv, Colormap::viridis, Colormap::coolwarm, Colormap::gray}) {
        EXPECT_EQ(parse_colormap(colormap_name(map)), map);
    }
    try {
        parse_colormap("rainbow");
        FAIL() << "expected an error";
    } catch (const UserError& e) {
        EXPECT_STREQ(e.what(), "unknown colormap 'rainbow' (expected one of jet, hsv, viridis, coolwarm, gray)");
    }
}

TEST(Colormap, OnlyCoolwarmIsDiverging) {
    EXPECT_TRUE(is_diverging(Colormap::coolwarm));
    for (Colormap map : {Colormap::jet, Colormap::hsv, Colormap::viridis, Colormap::gray}) {
        EXPECT_FALSE(is_diverging(map)) << colormap_name(map);
    }
}

}  // namespace
}  // namespace imp
