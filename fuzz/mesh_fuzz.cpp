// Fuzz target: `imp mesh` on a fuzzed script at resolution 8 on one thread: the box
// choice, the mesher, the topology checks of --stats, colouring by curvature and the
// GLB writer. The grid never exceeds 8 cells along the longest side, so no input
// makes a large mesh; a last byte that is odd meshes the box [-2, 2]^3 (--bounds),
// which lets unbounded shapes in too.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "app/mesh_job.hpp"
#include "fuzz/limits.hpp"
#include "fuzz/script_shape.hpp"

namespace {

// A folder of this process's own for the one file each input writes.
const std::string& output_file() {
    static const std::string path = [] {
        std::string folder = "/tmp/imp-mesh-fuzz-XXXXXX";
        if (!mkdtemp(folder.data())) std::abort();
        return folder + "/mesh.glb";
    }();
    return path;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    imp::fuzz::set_fuzzing_limits();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    auto run = imp::fuzz::run_script(data, size);
    const imp::Shape* shape = run->shape();
    if (!shape) return 0;

    imp::MeshRequest request;
    request.output = output_file();
    request.resolution = 8;
    request.threads = 1;
    request.quiet = true;
    request.stats = true;
    if (data[size - 1] & 1) request.bounds = imp::Bounds{glm::dvec3(-2.0), glm::dvec3(2.0)};
    imp::fuzz::NullStream out;
    imp::fuzz::NullStream err;
    (void)imp::run_mesh_job(*shape, request, out, err);
    return 0;
}
