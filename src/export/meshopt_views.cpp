#include "export/meshopt_views.hpp"

#include <algorithm>
#include <vector>

#include <meshoptimizer.h>

#include "base/user_error.hpp"

namespace imp {

std::string meshopt_encode(std::string_view bytes, std::size_t count, std::size_t stride,
                           MeshoptMode mode) {
    if (count * stride != bytes.size()) throw UserError("the meshopt encoder was given a view of the wrong size");
    std::vector<unsigned char> out;
    std::size_t size = 0;
    if (mode == MeshoptMode::attributes) {
        out.resize(meshopt_encodeVertexBufferBound(count, stride));
        size = meshopt_encodeVertexBuffer(out.data(), out.size(), bytes.data(), count, stride);
    } else {
        // The extension reads index streams of codec version 1.
        meshopt_encodeIndexVersion(1);
        std::vector<unsigned int> indices(count);
        unsigned int largest = 0;
        for (std::size_t i = 0; i < count; ++i) {
            if (stride == 2) {
                unsigned short s;
                std::copy_n(bytes.data() + 2 * i, 2, reinterpret_cast<char*>(&s));
                indices[i] = s;
            } else {
                std::copy_n(bytes.data() + 4 * i, 4, reinterpret_cast<char*>(&indices[i]));
            }
            largest = std::max(largest, indices[i]);
        }
        out.resize(meshopt_encodeIndexBufferBound(count, std::size_t{largest} + 1));
        size = meshopt_encodeIndexBuffer(out.data(), out.size(), indices.data(), count);
    }
    if (size == 0) throw UserError("the meshopt encoder failed");
    return std::string(reinterpret_cast<const char*>(out.data()), size);
}

}  // namespace imp
