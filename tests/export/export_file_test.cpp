#include "export/export_file.hpp"

#include <gtest/gtest.h>

#include "base/user_error.hpp"
#include "export/surface_colors.hpp"
#include "sample_meshes.hpp"

namespace imp {
namespace {

ExportScene small_scene() {
    Mesh mesh = test::icosphere(1.0f, 1);
    HugePageVector<double> h(mesh.positions.size(), 1.0);
    ExportScene scene;
    scene.surfaces.push_back(colored_surface(std::move(mesh), std::move(h), SurfaceColoring{}));
    return scene;
}

TEST(ExportFile, TheExtensionPicksTheFormat) {
    EXPECT_EQ(file_format_for("a/b.glb"), FileFormat::glb);
    EXPECT_EQ(file_format_for("b.gltf"), FileFormat::gltf);
    EXPECT_EQ(file_format_for("b.STL"), FileFormat::stl);
    EXPECT_EQ(file_format_for("b.obj"), FileFormat::obj);
    EXPECT_EQ(file_format_for("b.Ply"), FileFormat::ply);
}

std::string format_error(const std::string& path) {
    try {
        file_format_for(path);
    } catch (const UserError& e) {
        return e.what();
    }
    return "no error";
}

TEST(ExportFile, UnknownExtensionsListTheSupportedOnes) {
    EXPECT_EQ(format_error("out.xyz"),
              "cannot write 'out.xyz': unknown format '.xyz' (supported: .glb, .gltf, .stl, .obj, .ply)");
    EXPECT_EQ(format_error("out"),
              "cannot write 'out': the file name has no extension to pick the format "
              "(supported: .glb, .gltf, .stl, .obj, .ply)");
}

TEST(ExportFile, WritesEachFormatToDisk) {
    test::TempDir dir;
    const ExportScene scene = small_scene();
    for (FileFormat format : {FileFormat::glb, FileFormat::gltf, FileFormat::stl, FileFormat::obj, FileFormat::ply}) {
        const auto path = dir / ("out" + std::string(file_format_extension(format)));
        write_scene(path, scene);
        EXPECT_EQ(test::read_file(path), std::string(encode_scene(scene, format)));
    }
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"out.glb", "out.gltf", "out.obj", "out.ply", "out.stl"}));
}

TEST(ExportFile, BadSceneLeavesAnExistingFileUntouched) {
    test::TempDir dir;
    test::write_text(dir / "out.glb", "the previous run's output");
    ExportScene bad = small_scene();
    bad.surfaces[0].mesh.indices.push_back(0);   // not a whole triangle
    try {
        write_scene(dir / "out.glb", bad);
        FAIL() << "expected an error";
    } catch (const UserError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write '" + (dir / "out.glb").string() +
                                             "': surface 'surface': 241 indices is not a whole number of triangles");
    }
    EXPECT_EQ(test::read_file(dir / "out.glb"), "the previous run's output");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.glb"});
}

TEST(ExportFile, MissingDirectoryLeavesNothing) {
    test::TempDir dir;
    EXPECT_THROW(write_scene(dir / "missing" / "out.stl", small_scene()), UserError);
    EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace imp
