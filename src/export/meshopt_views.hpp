#pragma once
// Internal to the glTF writer: EXT_meshopt_compression. Each bufferView keeps its place
// in an uncompressed "fallback" buffer that holds no bytes, and points through the
// extension at its compressed stream in the buffer the file does hold: vertex
// attributes in meshoptimizer's ATTRIBUTES mode, triangle indices in TRIANGLES mode.

#include <cstddef>
#include <string>
#include <string_view>

namespace imp {

enum class MeshoptMode { attributes, triangles };

// The compressed stream of `count` elements of `stride` bytes each (stride a multiple
// of 4, at most 256, for attributes; 2 or 4 for triangle indices, count a multiple of 3).
std::string meshopt_encode(std::string_view bytes, std::size_t count, std::size_t stride,
                           MeshoptMode mode);

inline constexpr const char* kMeshoptExtension = "EXT_meshopt_compression";
inline constexpr const char* kQuantizationExtension = "KHR_mesh_quantization";

}  // namespace imp
