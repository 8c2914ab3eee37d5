#pragma once
// Reading a written .glb's arrays back in the app tests: an accessor's floats
// (tightly packed, as imp writes them) and a primitive's indices, 16- or 32-bit.

#include <cstdint>
#include <cstring>
#include <vector>

#include <tiny_gltf.h>

namespace imp::test {

inline std::vector<float> gltf_floats(const tinygltf::Model& m, int accessor_index) {
    const auto& a = m.accessors[accessor_index];
    const auto& view = m.bufferViews[a.bufferView];
    const auto& buffer = m.buffers[view.buffer];
    std::vector<float> out(a.count * tinygltf::GetNumComponentsInType(a.type));
    std::memcpy(out.data(), buffer.data.data() + view.byteOffset + a.byteOffset, out.size() * sizeof(float));
    return out;
}

// 16-bit indices where they suffice, as imp writes them.
inline std::vector<std::uint32_t> gltf_indices(const tinygltf::Model& m, int accessor_index) {
    const auto& a = m.accessors[accessor_index];
    const auto& view = m.bufferViews[a.bufferView];
    const unsigned char* at = m.buffers[view.buffer].data.data() + view.byteOffset + a.byteOffset;
    std::vector<std::uint32_t> out(a.count);
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
            std::uint16_t narrow = 0;
            std::memcpy(&narrow, at + 2 * i, sizeof narrow);
            out[i] = narrow;
        } else {
            std::memcpy(&out[i], at + 4 * i, sizeof out[i]);
        }
    }
    return out;
}

}  // namespace imp::test
