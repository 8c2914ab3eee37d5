#pragma once
// The file formats, each encoded to bytes in memory (write_scene in export_file.hpp
// puts them on disk atomically). All throw UserError on a bad scene.
//   glb   binary glTF 2.0: one JSON chunk, one BIN chunk
//   gltf  glTF 2.0 JSON with the buffer embedded as a base64 data URI
//   stl   binary STL, face normals; triangle surfaces only
//   obj   Wavefront OBJ: v (with "r g b" sRGB when coloured), vn, f; surfaces only
//   ply   binary little-endian PLY: float position and normal, uchar sRGB colour,
//         float curvature, uint faces; surfaces only

#include <string>

#include "export/atomic_file.hpp"
#include "export/scene.hpp"
#include "base/huge_pages.hpp"

namespace imp {

// A whole file in memory: tens of MB for a fine mesh, written once, so in huge pages
// once it passes kLargeBlock (base/huge_pages.hpp).
using EncodedBytes = std::basic_string<char, std::char_traits<char>, HugePageAllocator<char>>;

std::string encode_glb(const ExportScene& scene);
// The same bytes, handed to `sink` piece by piece: the mesh's arrays go to it as they
// are, without a copy.
void encode_glb(const ExportScene& scene, const ByteSink& sink);
std::string encode_gltf(const ExportScene& scene);
EncodedBytes encode_stl(const ExportScene& scene);
EncodedBytes encode_obj(const ExportScene& scene);
EncodedBytes encode_ply(const ExportScene& scene);

}  // namespace imp
