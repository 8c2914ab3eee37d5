#pragma once
// Meshes with known curvature, built here so the export tests need no mesher.

#include <filesystem>
#include <string>
#include <vector>

#include "mesh/mesh.hpp"

namespace imp::test {

// A subdivided icosahedron on the sphere of radius r: every vertex exactly on it (up
// to float), normals p / |p|.
Mesh icosphere(float radius, int subdivisions);

struct TorusSample {
    Mesh mesh;
    HugePageVector<double> mean;    // closed forms at each vertex (the reference table's)
    HugePageVector<double> gauss;
};
// The torus of radii R (to the tube's centre) and r (the tube) about the z axis.
TorusSample torus(double R, double r, int around, int tube);

// A fresh empty directory under the system's temporary directory, removed at the end.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
    // The names of the entries in it, sorted.
    std::vector<std::string> entries() const;

private:
    std::filesystem::path path_;
};

std::string read_file(const std::filesystem::path& path);

// A mesh's array (in huge pages) as a plain vector, to compare with what a file holds.
template <class T>
std::vector<T> plain(const HugePageVector<T>& values) {
    return {values.begin(), values.end()};
}
void write_text(const std::filesystem::path& path, const std::string& text);

}  // namespace imp::test
