#include "eval/import_policy.hpp"

#include <algorithm>
#include <cstdlib>
#include <string_view>

namespace imp {

namespace {

std::filesystem::path resolved(const std::filesystem::path& p) {
    std::error_code ec;
    std::filesystem::path absolute = std::filesystem::absolute(p.empty() ? "." : p, ec);
    std::filesystem::path canonical = std::filesystem::weakly_canonical(absolute, ec);
    return ec ? absolute.lexically_normal() : canonical;
}

// Whether `path` is `folder` or inside it, symbolic links followed in both.
bool inside(const std::filesystem::path& path, const std::filesystem::path& folder) {
    const std::filesystem::path p = resolved(path), f = resolved(folder);
    if (f.empty()) return false;
    auto [fi, pi] = std::mismatch(f.begin(), f.end(), p.begin(), p.end());
    // A trailing separator leaves an empty last element in `f`.
    return fi == f.end() || (std::next(fi) == f.end() && fi->empty());
}

}  // namespace

ImportPolicy import_policy_from_environment(bool allow_any) {
    ImportPolicy policy;
    policy.allow_any = allow_any;
    if (const char* list = std::getenv("IMP_PATH")) {
        std::string_view rest = list;
        while (!rest.empty()) {
            const std::size_t colon = rest.find(':');
            const std::string_view folder = rest.substr(0, colon);
            if (!folder.empty()) policy.library_path.emplace_back(folder);
            if (colon == std::string_view::npos) break;
            rest.remove_prefix(colon + 1);
        }
    }
    return policy;
}

ResolvedImport resolve_import(const ImportPolicy& policy, const std::filesystem::path& directory,
                              const std::filesystem::path& tree, const std::string& written) {
    const std::filesystem::path given(written);
    std::filesystem::path path = (directory / given).lexically_normal();
    std::error_code ec;
    if (!given.is_absolute() && !std::filesystem::exists(path, ec)) {
        for (const std::filesystem::path& folder : policy.library_path) {
            std::filesystem::path candidate = (folder / given).lexically_normal();
            if (std::filesystem::exists(candidate, ec)) {
                path = candidate;
                break;
            }
        }
    }
    if (policy.allow_any) return {path, ""};
    if (given.is_absolute()) return {path, "an absolute path is allowed only with --allow-any-import"};
    if (inside(path, tree)) return {path, ""};
    for (const std::filesystem::path& folder : policy.library_path)
        if (inside(path, folder)) return {path, ""};
    return {path, "it is outside the script's folder and the library path ($IMP_PATH); "
                  "--allow-any-import allows it"};
}

}  // namespace imp
