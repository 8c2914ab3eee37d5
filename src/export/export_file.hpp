#pragma once
// Writing a scene to a file whose extension picks the format: .glb, .gltf (buffers
// embedded), .stl (binary), .obj, .ply (case-insensitive). The file is written
// atomically: a failed run leaves no file behind and never damages an existing one.

#include <filesystem>
#include <string>
#include <string_view>

#include "export/atomic_file.hpp"
#include "export/encoders.hpp"
#include "export/scene.hpp"

namespace imp {

enum class FileFormat { glb, gltf, stl, obj, ply };

// Throws UserError: "cannot write 'out.xyz': unknown format '.xyz' (supported: .glb,
// .gltf, .stl, .obj, .ply)".
FileFormat file_format_for(const std::filesystem::path& path);
// A format by its name, "glb" or ".glb" (any case). Throws UserError naming the names.
FileFormat parse_file_format(std::string_view name);
std::string_view file_format_extension(FileFormat format);   // ".glb"
std::string_view supported_extensions();                     // ".glb, .gltf, .stl, .obj, .ply"

EncodedBytes encode_scene(const ExportScene& scene, FileFormat format);

// Encodes in memory first, so bad input fails before the disk is touched. Throws
// UserError whose message starts "cannot write '<path>': ".
void write_scene(const std::filesystem::path& path, const ExportScene& scene,
                 const AtomicWriteOptions& options = {});

}  // namespace imp
