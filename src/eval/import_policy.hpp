#pragma once
// Which files `import` may read. By default only files in the folder tree of the
// script at the top of the import chain (for standard input and a REPL session: the
// current folder), or in a folder of the library path ($IMP_PATH, folders separated
// by `:`); an absolute path, or `..` (or a symbolic link) that leads out of those
// trees, needs `allow_any`. Whatever the path, only a regular file no larger than
// kMaxImportBytes is read: no devices, FIFOs, sockets or folders.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace imp {

inline constexpr std::size_t kMaxImportBytes = 64u << 20;
inline constexpr std::size_t kMaxImportDepth = 64;   // imports within imports

struct ImportPolicy {
    std::vector<std::filesystem::path> library_path;   // searched after the importer's folder
    bool allow_any = false;                            // --allow-any-import
};

// The policy with the library path read from $IMP_PATH.
ImportPolicy import_policy_from_environment(bool allow_any);

struct ResolvedImport {
    std::filesystem::path path;   // the file to read (when error is empty)
    std::string error;            // why the import is refused, e.g. "is outside ..."
};

// Where `written` (the path in the import statement) leads, for a module in
// `directory` whose import chain starts in the folder `tree`.
ResolvedImport resolve_import(const ImportPolicy& policy, const std::filesystem::path& directory,
                              const std::filesystem::path& tree, const std::string& written);

}  // namespace imp
