// STL, OBJ and PLY, read back by small readers written here for the purpose.

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>

#include "export/encoders.hpp"
#include "base/user_error.hpp"
#include "export/surface_colors.hpp"
#include "sample_meshes.hpp"

namespace imp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Little-endian reads from a byte string.
class Reader {
public:
    Reader(const std::string& bytes, std::size_t at) : bytes_(bytes), at_(at) {}
    std::uint8_t u8() { return static_cast<std::uint8_t>(bytes_.at(at_++)); }
    std::uint16_t u16() { return static_cast<std::uint16_t>(u8() | (u8() << 8)); }
    std::uint32_t u32() {
        std::uint32_t v = 0;
        for (int shift = 0; shift < 32; shift += 8) v |= static_cast<std::uint32_t>(u8()) << shift;
        return v;
    }
    float f32() {
        const std::uint32_t bits = u32();
        float f;
        std::memcpy(&f, &bits, 4);
        return f;
    }
    glm::vec3 vec3() {
        const float x = f32(), y = f32();
        return {x, y, f32()};
    }
    std::size_t at() const { return at_; }

private:
    const std::string& bytes_;
    std::size_t at_;
};

ExportScene colored_torus(std::size_t undefined_vertex) {
    test::TorusSample torus = test::torus(2.0, 0.5, 16, 8);
    torus.gauss[undefined_vertex] = kNaN;
    ExportScene scene;
    scene.surfaces.push_back(colored_surface(torus.mesh, torus.gauss,
                                             {ColorBy::gauss, Colormap::jet, RangeSpec::exactly(-2.0, 2.0)}, "torus"));
    return scene;
}

TEST(Stl, BinaryStlHoldsEveryTriangleWithOutwardFaceNormals) {
    ExportScene scene;
    scene.surfaces.push_back(colored_surface(test::icosphere(2.0f, 2), {}, {ColorBy::none}, "sphere"));
    const Mesh& mesh = scene.surfaces[0].mesh;
    const std::string bytes(encode_stl(scene));
    ASSERT_EQ(bytes.size(), 84 + 50 * mesh.triangle_count());
    EXPECT_NE(bytes.substr(0, 5), "solid");   // would read as ASCII STL
    EXPECT_EQ(bytes.substr(0, 4), "imp ");
    Reader in(bytes, 80);
    ASSERT_EQ(in.u32(), mesh.triangle_count());
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        const glm::vec3 n = in.vec3();
        const glm::vec3 a = in.vec3(), b = in.vec3(), c = in.vec3();
        EXPECT_EQ(a, mesh.positions[mesh.indices[3 * t]]);
        EXPECT_EQ(b, mesh.positions[mesh.indices[3 * t + 1]]);
        EXPECT_EQ(c, mesh.positions[mesh.indices[3 * t + 2]]);
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
        EXPECT_GT(glm::dot(n, glm::normalize(a + b + c)), 0.99f);   // outward, flat
        EXPECT_EQ(in.u16(), 0u);
    }
}

TEST(Stl, RefusesAScenewithoutSurfaces) {
    ExportScene scene;
    scene.lines.push_back(LinePart{"g", {{0, 0, 0}, {1, 0, 0}}, {}, {}, glm::vec3(1.0f)});
    EXPECT_THROW(encode_stl(scene), UserError);
}

TEST(Obj, ObjListsPositionsColoursNormalsAndFaces) {
    const ExportScene scene = colored_torus(3);
    const TrianglePart& part = scene.surfaces[0];
    const std::string text(encode_obj(scene));
    std::istringstream in(text);
    std::string line;
    std::vector<glm::vec3> v, c, vn;
    std::vector<std::uint32_t> faces;
    std::vector<std::string> comments, objects;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        std::string tag;
        fields >> tag;
        if (tag == "#") {
            comments.push_back(line);
        } else if (tag == "o") {
            objects.push_back(line.substr(2));
        } else if (tag == "v") {
            glm::vec3 p, rgb;
            fields >> p.x >> p.y >> p.z >> rgb.r >> rgb.g >> rgb.b;
            ASSERT_TRUE(fields) << line;
            v.push_back(p);
            c.push_back(rgb);
        } else if (tag == "vn") {
            glm::vec3 n;
            fields >> n.x >> n.y >> n.z;
            vn.push_back(n);
        } else if (tag == "f") {
            for (int k = 0; k < 3; ++k) {
                std::string corner;
                fields >> corner;
                const auto slash = corner.find("//");
                ASSERT_NE(slash, std::string::npos) << line;
                EXPECT_EQ(corner.substr(0, slash), corner.substr(slash + 2));
                faces.push_back(static_cast<std::uint32_t>(std::stoul(corner.substr(0, slash)) - 1));
            }
        } else {
            ADD_FAILURE() << "unexpected line: " << line;
        }
    }
    EXPECT_EQ(objects, std::vector<std::string>{"torus"});
    ASSERT_EQ(comments.size(), 2u);
    EXPECT_EQ(comments[1], "# colour: gauss curvature, colormap jet, range [-2, 2], 1 undefined vertices in grey");
    EXPECT_EQ(v, test::plain(part.mesh.positions));   // shortest round-trip formatting: exact
    EXPECT_EQ(c, colors_for(part.curvature, Colormap::jet, ColorRange{-2.0, 2.0}));
    EXPECT_EQ(c[3], kUndefinedGray);
    ASSERT_EQ(vn.size(), v.size());
    for (std::size_t i = 0; i < vn.size(); ++i) EXPECT_NEAR(glm::distance(vn[i], part.mesh.normals[i]), 0.0f, 1e-6f);
    EXPECT_EQ(faces, test::plain(part.mesh.indices));
}

TEST(Obj, SecondPartIndicesContinueFromTheFirst) {
    ExportScene scene;
    scene.surfaces.push_back(colored_surface(test::icosphere(1.0f, 0), {}, {ColorBy::none}, "a"));
    scene.surfaces.push_back(colored_surface(test::icosphere(1.0f, 0), {}, {ColorBy::none}, "b"));
    const std::string text(encode_obj(scene));
    EXPECT_NE(text.find("\no a\n"), std::string::npos);
    EXPECT_NE(text.find("\no b\n"), std::string::npos);
    // icosphere(…, 0) starts with the triangle 0 11 5; in part b that is 13 24 18.
    EXPECT_NE(text.find("\nf 1//1 12//12 6//6\n"), std::string::npos);
    EXPECT_NE(text.find("\nf 13//13 24//24 18//18\n"), std::string::npos);
}

TEST(Ply, BinaryPlyHoldsPositionsNormalsColoursCurvatureAndFaces) {
    const ExportScene scene = colored_torus(7);
    const TrianglePart& part = scene.surfaces[0];
    const std::string bytes(encode_ply(scene));
    const std::string end = "end_header\n";
    const std::size_t header_end = bytes.find(end);
    ASSERT_NE(header_end, std::string::npos);
    const std::string header = bytes.substr(0, header_end + end.size());
    const std::size_t n = part.mesh.positions.size(), f = part.mesh.triangle_count();
    EXPECT_EQ(header.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
    EXPECT_NE(header.find("comment torus: gauss curvature, colormap jet, range -2 2, undefined 1\n"), std::string::npos);
    const std::string elements =
        "element vertex " + std::to_string(n) +
        "\nproperty float x\nproperty float y\nproperty float z\n"
        "property float nx\nproperty float ny\nproperty float nz\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\n"
        "property float curvature\n"
        "element face " + std::to_string(f) + "\nproperty list uchar uint vertex_indices\nend_header\n";
    EXPECT_NE(header.find(elements), std::string::npos) << header;
    ASSERT_EQ(bytes.size(), header.size() + n * (6 * 4 + 3 + 4) + f * (1 + 3 * 4));

    Reader in(bytes, header.size());
    const std::vector<glm::vec3> colors = colors_for(part.curvature, Colormap::jet, ColorRange{-2.0, 2.0});
    for (std::size_t i = 0; i < n; ++i) {
        EXPECT_EQ(in.vec3(), part.mesh.positions[i]);
        EXPECT_NEAR(glm::distance(in.vec3(), part.mesh.normals[i]), 0.0f, 1e-6f);
        const glm::u8vec3 want(glm::round(glm::clamp(colors[i], 0.0f, 1.0f) * 255.0f));
        const std::uint8_t r = in.u8(), g = in.u8(), b = in.u8();
        EXPECT_EQ(glm::u8vec3(r, g, b), want) << i;
        const float k = in.f32();
        EXPECT_EQ(k, i == 7 ? 0.0f : static_cast<float>(part.curvature[i])) << i;
    }
    EXPECT_EQ(glm::u8vec3(102), glm::u8vec3(glm::round(kUndefinedGray * 255.0f)));   // sRGB 0.4
    for (std::size_t t = 0; t < f; ++t) {
        ASSERT_EQ(in.u8(), 3u);
        for (int k = 0; k < 3; ++k) EXPECT_EQ(in.u32(), part.mesh.indices[3 * t + static_cast<std::size_t>(k)]);
    }
    EXPECT_EQ(in.at(), bytes.size());
}

TEST(Ply, UncolouredSurfaceHasNoColourOrCurvatureProperties) {
    ExportScene scene;
    scene.surfaces.push_back(colored_surface(test::icosphere(1.0f, 1), {}, {ColorBy::none}, "plain"));
    const std::string bytes(encode_ply(scene));
    EXPECT_EQ(bytes.find("property uchar red"), std::string::npos);
    EXPECT_EQ(bytes.find("property float curvature"), std::string::npos);
    const std::size_t body = bytes.find("end_header\n") + 11;
    const Mesh& mesh = scene.surfaces[0].mesh;
    EXPECT_EQ(bytes.size(), body + mesh.positions.size() * 24 + mesh.triangle_count() * 13);
}

}  // namespace
}  // namespace imp
