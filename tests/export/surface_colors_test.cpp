#include "export/surface_colors.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include <gtest/gtest.h>

#include "base/user_error.hpp"
#include "color/linear_light.hpp"
#include "sample_meshes.hpp"

namespace imp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(SurfaceColors, ValuesMapThroughTheRangeAndUndefinedIsGrey) {
    const std::vector<double> v = {-1.0, 0.0, 1.0, 5.0, kNaN, std::numeric_limits<double>::infinity()};
    const auto c = colors_for(v, Colormap::coolwarm, ColorRange{-1.0, 1.0});
    ASSERT_EQ(c.size(), v.size());
    EXPECT_EQ(c[0], glm::vec3(colormap_srgb(Colormap::coolwarm, 0.0)));
    EXPECT_EQ(c[1], glm::vec3(colormap_srgb(Colormap::coolwarm, 0.5)));
    EXPECT_EQ(c[2], glm::vec3(colormap_srgb(Colormap::coolwarm, 1.0)));
    EXPECT_EQ(c[3], c[2]);   // beyond the range: the end colour
    EXPECT_EQ(c[4], kUndefinedGray);
    EXPECT_EQ(c[5], kUndefinedGray);
}

TEST(SurfaceColors, ColoredSurfaceRecordsTheLegend) {
    Mesh mesh = test::icosphere(1.0f, 1);
    HugePageVector<double> k(mesh.positions.size());
    for (std::size_t i = 0; i < k.size(); ++i) k[i] = mesh.positions[i].z;   // -1 .. 1
    k[0] = kNaN;
    k[1] = kNaN;
    const TrianglePart part = colored_surface(mesh, k, {ColorBy::kmax, Colormap::gray, RangeSpec::automatic()}, "s");
    ASSERT_TRUE(part.legend.has_value());
    EXPECT_EQ(part.legend->quantity, "kmax");
    EXPECT_EQ(part.legend->colormap, Colormap::gray);
    EXPECT_EQ(part.legend->undefined_count, 2u);
    EXPECT_EQ(part.legend->range, auto_range(k, Colormap::gray));
    // A sequential map: the 2nd and 98th percentiles, not made symmetric.
    EXPECT_EQ(part.legend->range, (ColorRange{*percentile(k, 2.0), *percentile(k, 98.0)}));
    EXPECT_TRUE(part.colors_from_curvature);
    EXPECT_TRUE(part.colors.empty());   // made as the file is written
    EXPECT_EQ(VertexColors(part).srgb(0), kUndefinedGray);
    EXPECT_EQ(part.mesh.positions, mesh.positions);
    ASSERT_EQ(part.curvature.size(), k.size());
    EXPECT_TRUE(std::isnan(part.curvature[0]));   // kept raw; the writers replace it
    EXPECT_EQ(part.curvature[2], k[2]);
    EXPECT_EQ(part.base_color, glm::vec3(1.0f));
}

TEST(SurfaceColors, ColorNoneIgnoresCurvature) {
    const TrianglePart part = colored_surface(test::icosphere(1.0f, 0), {}, {ColorBy::none}, "plain");
    EXPECT_TRUE(part.colors.empty());
    EXPECT_FALSE(part.colors_from_curvature);
    EXPECT_TRUE(VertexColors(part).empty());
    EXPECT_TRUE(part.curvature.empty());
    EXPECT_FALSE(part.legend.has_value());
    EXPECT_EQ(part.base_color, kPlainGray);
}

TEST(SurfaceColors, ColoursMadePerVertexEqualTheWholeArrayOnes) {
    // Values across and beyond the range, undefined ones among them, on every map.
    Mesh mesh = test::icosphere(1.0f, 4);
    HugePageVector<double> k(mesh.positions.size());
    for (std::size_t i = 0; i < k.size(); ++i) k[i] = 3.0 * mesh.positions[i].x + 0.5 * std::sin(7.0 * i);
    for (std::size_t i = 0; i < k.size(); i += 37) k[i] = kNaN;
    for (Colormap map : {Colormap::jet, Colormap::hsv, Colormap::viridis, Colormap::coolwarm, Colormap::gray}) {
        const TrianglePart part = colored_surface(mesh, k, {ColorBy::gauss, map, RangeSpec::exactly(-2.0, 2.5)});
        const std::vector<glm::vec3> whole = colors_for(k, map, ColorRange{-2.0, 2.5});
        const VertexColors colors(part);
        ASSERT_FALSE(colors.empty());
        for (std::size_t v = 0; v < k.size(); ++v) {
            ASSERT_EQ(colors.srgb(v), whole[v]) << colormap_name(map) << " " << v;
            ASSERT_EQ(colors.linear(v), linear_light(whole[v])) << colormap_name(map) << " " << v;
        }
    }
}

TEST(SurfaceColors, StoredColoursAreTakenAsTheyAre) {
    TrianglePart part;
    part.mesh = test::icosphere(1.0f, 0);
    part.colors.assign(part.mesh.positions.size(), glm::vec3(0.25f, 0.5f, 1.0f));
    part.curvature.assign(part.mesh.positions.size(), 1.0);   // written, but not the colour
    const VertexColors colors(part);
    EXPECT_EQ(colors.srgb(3), glm::vec3(0.25f, 0.5f, 1.0f));
    EXPECT_EQ(colors.linear(3), linear_light(glm::vec3(0.25f, 0.5f, 1.0f)));
}

TEST(SurfaceColors, ConvertsOptionalAndFloatCurvature) {
    const std::vector<std::optional<double>> opt = {0.5, std::nullopt, -2.0};
    const auto v = curvature_values(opt);
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[0], 0.5);
    EXPECT_TRUE(std::isnan(v[1]));
    EXPECT_EQ(v[2], -2.0);
    const std::vector<float> f = {0.25f, std::nanf("")};
    const auto w = curvature_values(f);
    EXPECT_EQ(w[0], 0.25);
    EXPECT_TRUE(std::isnan(w[1]));
}

TEST(SurfaceColors, ParsesTheColourOption) {
    EXPECT_EQ(parse_color_by("gauss"), ColorBy::gauss);
    EXPECT_EQ(parse_color_by("none"), ColorBy::none);
    for (ColorBy by : {ColorBy::mean, ColorBy::gauss, ColorBy::kmax, ColorBy::kmin, ColorBy::none}) {
        EXPECT_EQ(parse_color_by(color_by_name(by)), by);
    }
    try {
        parse_color_by("H");
        FAIL() << "expected an error";
    } catch (const UserError& e) {
        EXPECT_STREQ(e.what(), "unknown curvature 'H' to colour by (expected one of mean, gauss, kmax, kmin, none)");
    }
}

}  // namespace
}  // namespace imp
