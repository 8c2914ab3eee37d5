#include "export/export_file.hpp"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "export/atomic_file.hpp"
#include "export/encoders.hpp"
#include "base/user_error.hpp"
#include "source/suggest.hpp"

namespace imp {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string cannot_write(const std::filesystem::path& path) { return "cannot write '" + path.string() + "': "; }

}  // namespace

// Every format, in the order the messages list them.
constexpr FileFormat kFormats[] = {FileFormat::glb, FileFormat::gltf, FileFormat::stl, FileFormat::obj,
                                   FileFormat::ply};

FileFormat file_format_for(const std::filesystem::path& path) {
    const std::string ext = lower(path.extension().string());
    for (FileFormat f : kFormats) {
        if (ext == file_format_extension(f)) return f;
    }
    if (ext.empty()) {
        throw UserError(cannot_write(path) + "the file name has no extension to pick the format (supported: " +
                          std::string(supported_extensions()) + ")");
    }
    std::vector<std::string> known;
    for (FileFormat f : kFormats) known.emplace_back(file_format_extension(f));
    throw UserError(cannot_write(path) + "unknown format '" + path.extension().string() + "'" +
                      did_you_mean(ext, known) + " (supported: " + std::string(supported_extensions()) + ")");
}

FileFormat parse_file_format(std::string_view name) {
    const std::string ext = name.starts_with('.') ? lower(std::string(name)) : "." + lower(std::string(name));
    std::vector<std::string> known;
    for (FileFormat f : kFormats) {
        if (ext == file_format_extension(f)) return f;
        known.emplace_back(file_format_extension(f).substr(1));
    }
    throw UserError("unknown format '" + std::string(name) + "'" + did_you_mean(name, known) +
                      " (expected one of glb, gltf, stl, obj, ply)");
}

std::string_view file_format_extension(FileFormat format) {
    switch (format) {
        case FileFormat::glb: return ".glb";
        case FileFormat::gltf: return ".gltf";
        case FileFormat::stl: return ".stl";
        case FileFormat::obj: return ".obj";
        case FileFormat::ply: return ".ply";
    }
    return "";
}

std::string_view supported_extensions() { return ".glb, .gltf, .stl, .obj, .ply"; }

EncodedBytes encode_scene(const ExportScene& scene, FileFormat format) {
    switch (format) {
        case FileFormat::glb: {
            EncodedBytes bytes;
            encode_glb(scene, [&bytes](std::string_view piece) { bytes += piece; });
            return bytes;
        }
        case FileFormat::gltf: return EncodedBytes(encode_gltf(scene));
        case FileFormat::stl: return encode_stl(scene);
        case FileFormat::obj: return encode_obj(scene);
        case FileFormat::ply: return encode_ply(scene);
    }
    throw UserError("unknown file format");
}

void write_scene(const std::filesystem::path& path, const ExportScene& scene, const AtomicWriteOptions& options) {
    const FileFormat format = file_format_for(path);
    if (format == FileFormat::glb) {
        // Streamed, so the mesh goes to the file without a copy in memory. The file's
        // own errors already name it; the encoder's get the name here.
        write_file_atomically(path, [&](const ByteSink& sink) {
            bool writing_failed = false;
            const ByteSink watched = [&](std::string_view piece) {
                try {
                    sink(piece);
                } catch (...) {
                    writing_failed = true;
                    throw;
                }
            };
            try {
                encode_glb(scene, watched);
            } catch (const UserError& e) {
                if (writing_failed) throw;
                throw UserError(cannot_write(path) + e.what());
            }
        }, options);
        return;
    }
    EncodedBytes bytes;
    try {
        bytes = encode_scene(scene, format);
    } catch (const UserError& e) {
        throw UserError(cannot_write(path) + e.what());
    }
    write_file_atomically(path, bytes, options);
}

}  // namespace imp
