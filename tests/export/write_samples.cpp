// Writes sample glTF files for the validator test: every colormap, every curvature
// kind, --unlit, --color none, undefined vertices, vertices on creases, a lines part,
// both containers, and compressed files.
// Usage: export_write_samples DIR; prints the paths it wrote, one a line.

#include <cmath>
#include <iostream>
#include <limits>

#include "base/user_error.hpp"
#include "export/export_file.hpp"
#include "export/surface_colors.hpp"
#include "sample_meshes.hpp"

namespace {

using namespace imp;

ExportScene torus_scene(ColorBy by, Colormap map, bool unlit) {
    test::TorusSample torus = test::torus(2.0, 0.7, 48, 24);
    HugePageVector<double> values = by == ColorBy::gauss ? torus.gauss : torus.mean;
    if (by == ColorBy::kmin) {
        for (std::size_t i = 0; i < values.size(); ++i) {
            const double h = torus.mean[i], k = torus.gauss[i];
            values[i] = h - std::sqrt(std::max(0.0, h * h - k));
        }
    }
    values[0] = std::numeric_limits<double>::quiet_NaN();   // an undefined vertex
    ExportScene scene;
    scene.name = "torus";
    scene.unlit = unlit;
    scene.surfaces.push_back(colored_surface(torus.mesh, values, {by, map, RangeSpec::automatic()}, "torus"));
    return scene;
}

// A sphere with vertices marked on creases and singular (_FEATURE, feature_vertices).
ExportScene sphere_with_features(bool compress) {
    Mesh mesh = test::icosphere(1.5f, 3);
    VertexCurvatures v;
    v.values.assign(mesh.positions.size(), 1.0 / 1.5);
    v.features.assign(mesh.positions.size(), SurfaceFeature::smooth);
    for (std::size_t i = 0; i < mesh.positions.size(); i += 9) v.features[i] = static_cast<SurfaceFeature>(1 + i % 3);
    ExportScene scene;
    scene.name = "sphere";
    scene.compress = compress;
    scene.surfaces.push_back(colored_surface_with_features(std::move(mesh), std::move(v), {}, "sphere"));
    return scene;
}

ExportScene sphere_with_gradients() {
    Mesh mesh = test::icosphere(1.5f, 3);
    HugePageVector<double> h(mesh.positions.size(), 1.0 / 1.5);
    ExportScene scene;
    scene.name = "sphere";
    LinePart gradients;
    gradients.name = "gradients";
    for (std::size_t i = 0; i < mesh.positions.size(); i += 7) {
        gradients.positions.push_back(mesh.positions[i]);
        gradients.positions.push_back(mesh.positions[i] + 0.2f * mesh.normals[i]);
        gradients.colors.insert(gradients.colors.end(), 2, glm::vec3(0.9f, 0.6f, 0.1f));
    }
    scene.surfaces.push_back(colored_surface(std::move(mesh), std::move(h), {}, "sphere"));
    scene.lines.push_back(std::move(gradients));
    return scene;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: export_write_samples DIR\n";
        return 2;
    }
    const std::filesystem::path dir = argv[1];
    try {
        std::filesystem::create_directories(dir);
        // Samples from an earlier run would be validated again: start afresh.
        for (const auto& entry : std::filesystem::directory_iterator(dir)) {
            const auto ext = entry.path().extension();
            if (ext == ".glb" || ext == ".gltf") std::filesystem::remove(entry.path());
        }
        auto write = [&](const std::string& name, const ExportScene& scene) {
            write_scene(dir / name, scene);
            std::cout << (dir / name).string() << "\n";
        };
        for (Colormap map : {Colormap::jet, Colormap::hsv, Colormap::viridis, Colormap::coolwarm, Colormap::gray}) {
            write("torus-mean-" + std::string(colormap_name(map)) + ".glb", torus_scene(ColorBy::mean, map, false));
        }
        write("torus-gauss-unlit.glb", torus_scene(ColorBy::gauss, Colormap::coolwarm, true));
        write("torus-kmin.gltf", torus_scene(ColorBy::kmin, Colormap::viridis, false));
        write("torus-none.glb", torus_scene(ColorBy::none, Colormap::coolwarm, false));
        write("sphere-features.glb", sphere_with_features(false));
        write("sphere-features-compressed.glb", sphere_with_features(true));
        write("sphere-gradients.glb", sphere_with_gradients());
        write("sphere-gradients.gltf", sphere_with_gradients());
        ExportScene big;
        Mesh mesh = test::icosphere(1.0f, 7);   // 32-bit indices
        HugePageVector<double> h(mesh.positions.size(), 1.0);
        big.surfaces.push_back(colored_surface(std::move(mesh), std::move(h), {}, "big sphere"));
        write("big-sphere.glb", big);
        // Compressed (KHR_mesh_quantization, EXT_meshopt_compression): 16- and 32-bit
        // indices, colours, and a lines part.
        ExportScene compressed = torus_scene(ColorBy::mean, Colormap::coolwarm, false);
        compressed.compress = true;
        write("torus-mean-compressed.glb", compressed);
        ExportScene compressed_lines = sphere_with_gradients();
        compressed_lines.compress = true;
        write("sphere-gradients-compressed.glb", compressed_lines);
        big.compress = true;
        write("big-sphere-compressed.glb", big);
    } catch (const std::exception& e) {
        std::cerr << "export_write_samples: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
