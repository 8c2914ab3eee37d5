#include "app/mesh_request.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <tbb/info.h>

#include "color/color_by.hpp"
#include "color/colormap.hpp"
#include "base/name_table.hpp"
#include "base/user_error.hpp"
#include "source/suggest.hpp"
#include "export/export_file.hpp"

namespace imp {

namespace {

constexpr int kDefaultGradientCount = 500;
// Any count is accepted and capped at the cores; only nonsense is refused.
constexpr int kMaxThreadsOption = 1000000;

std::optional<double> parse_double(std::string_view s) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    double v = 0.0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
    return v;
}

std::optional<long long> parse_integer(std::string_view s) {
    long long v = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
    return v;
}

// CLI11's own range checks word their errors poorly ("Value 1.5 not in range", the
// limits of a double written out in full); these say what the option needs.
CLI::Validator whole_number_in(int lo, int hi) {
    return CLI::Validator(
        [lo, hi](std::string& text) -> std::string {
            auto v = parse_integer(text);
            if (v && *v >= lo && *v <= hi) return {};
            return fmt::format("needs a whole number from {} to {}, got `{}`", lo, hi, text);
        },
        fmt::format("INT in [{} - {}]", lo, hi));
}

CLI::Validator positive_number() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            auto v = parse_double(text);
            if (v && *v > 0 && std::isfinite(*v)) return {};
            return fmt::format("needs a positive number, got `{}`", text);
        },
        "POSITIVE");
}

CLI::Validator distance() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            auto v = parse_double(text);
            if (v && *v >= 0 && std::isfinite(*v)) return {};
            return fmt::format("needs a distance of 0 or more, got `{}`", text);
        },
        "DISTANCE");
}

std::vector<std::string_view> split(std::string_view s, char sep) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    while (true) {
        std::size_t at = s.find(sep, start);
        parts.push_back(s.substr(start, at == std::string_view::npos ? at : at - start));
        if (at == std::string_view::npos) return parts;
        start = at + 1;
    }
}

Bounds parse_bounds(const std::string& text) {
    auto parts = split(text, ',');
    if (parts.size() != 6)
        throw std::invalid_argument(fmt::format(
            "--bounds needs six numbers X0,Y0,Z0,X1,Y1,Z1, got {} in `{}`", parts.size(), text));
    double v[6];
    for (int i = 0; i < 6; ++i) {
        auto d = parse_double(parts[i]);
        if (!d || !std::isfinite(*d))
            throw std::invalid_argument(fmt::format("--bounds: `{}` is not a number", parts[i]));
        v[i] = *d;
    }
    Bounds b = Bounds::box({v[0], v[1], v[2]}, {v[3], v[4], v[5]});
    for (int i = 0; i < 3; ++i)
        if (!(b.lo[i] < b.hi[i]))
            throw std::invalid_argument(fmt::format(
                "--bounds: the box is empty along {} ({} is not below {})", "xyz"[i], b.lo[i], b.hi[i]));
    return b;
}

SliceRequest parse_slice(const std::string& text) {
    auto eq = text.find('=');
    std::string axis = text.substr(0, eq);
    if (eq == std::string::npos || axis.size() != 1 || axis.find_first_of("xyz") != 0)
        throw std::invalid_argument(fmt::format("--slice needs AXIS=VALUE such as z=0, got `{}`", text));
    auto v = parse_double(std::string_view(text).substr(eq + 1));
    if (!v || !std::isfinite(*v))
        throw std::invalid_argument(fmt::format("--slice: `{}` is not a number", text.substr(eq + 1)));
    return {axis[0] - 'x', *v};
}

constexpr NamedValue<MeshMethod> kMeshMethods[] = {{"dual", MeshMethod::dual}, {"cubes", MeshMethod::cubes}};

MeshMethod parse_mesh_method(std::string_view name) {
    if (auto method = value_named<MeshMethod>(kMeshMethods, name)) return *method;
    throw UserError("--mesher: unknown mesher '" + std::string(name) + "'" +
                    did_you_mean(name, names_in<MeshMethod>(kMeshMethods)) + " (expected " +
                    joined_names<MeshMethod>(kMeshMethods) + ")");
}

}  // namespace

void add_mesh_options(CLI::App& app, MeshRequest& request, MeshOptionText& text) {
    app.add_option("-o,--output", request.output, "Output file: .glb, .gltf, .stl, .obj or .ply; - is standard output")
        ->required();
    app.add_option("--format", text.format, "With -o -: glb, gltf, stl, obj or ply");
    app.add_option("--shape", request.shape_name, "Mesh the binding NAME instead of the script's value");
    auto* res = app.add_option("--resolution", request.resolution, "Cells along the longest side of the bounds")
                    ->capture_default_str()->check(whole_number_in(1, 1 << 15));
    app.add_option("--cell", request.cell, "Cell size (the sampling distance); overrides --resolution")
        ->check(positive_number())->excludes(res);
    app.add_option("--bounds", text.bounds, "Meshing box X0,Y0,Z0,X1,Y1,Z1");
    app.add_option("--color", text.color, "Colour by: mean, gauss, kmax, kmin or none")->capture_default_str();
    app.add_option("--colormap", text.colormap, "jet, hsv, viridis, coolwarm or gray")->capture_default_str();
    app.add_option("--range", text.range, "Colour range: auto or LO,HI")->capture_default_str();
    app.add_flag("--unlit", request.unlit, "Add KHR_materials_unlit (colours shown as they are)");
    app.add_flag("--compress", request.compress,
                 "Quantize and compress the .glb (KHR_mesh_quantization, EXT_meshopt_compression)");
    app.add_flag("--cap", request.cap, "Close shapes cut by the bounds on the box's faces");
    app.add_option("--tolerance", request.tolerance,
                   "Merge cells where the surface is flat or gently curved, every point within this "
                   "distance of the surface (default 0.05 of a cell; 0: uniform cells)")
        ->check(distance());
    app.add_flag("--simplify", request.simplify,
                 "Then collapse edges for larger triangles still, within the same tolerance (slower)");
    app.add_option("--mesher", text.mesher,
                   "dual (vertices on sharp edges and corners) or cubes (marching cubes)")->capture_default_str();
    app.add_option("--threads", request.threads, "Worker threads for every stage (0: all cores; more than the cores: all cores)")
        ->check(whole_number_in(0, kMaxThreadsOption));
    app.add_flag("--stats", request.stats, "Print counts and time per phase");
    app.add_flag("--quiet", request.quiet, "No progress bar");
    app.add_flag("--force", request.force, "Replace the output file even if it is read-only");
    // A bare --gradients takes the default_str as its value.
    app.add_option("--gradients", text.gradients, "Add gradient vectors at N vertices (--gradients alone: 500)")
        ->expected(0, 1)->type_name("N")->default_str(std::to_string(kDefaultGradientCount));
    app.add_option("--gradient-scale", request.gradient_scale, "Scale the gradient lines (length 0.1 |grad f| times this)")
        ->check(positive_number());
    app.add_option("--slice", text.slice, "Add a plane AXIS=VALUE coloured by the field's value, e.g. z=0");
}

void finish_mesh_request(MeshRequest& request, const MeshOptionText& text) {
    try {
        request.coloring.by = parse_color_by(text.color);
        request.method = parse_mesh_method(text.mesher);
        if ((request.tolerance || request.simplify) && request.method != MeshMethod::dual)
            throw std::invalid_argument(fmt::format("{} merges and simplifies the dual mesher's meshes; drop --mesher cubes",
                                                    request.tolerance ? "--tolerance" : "--simplify"));
        if (request.simplify && request.tolerance && *request.tolerance == 0.0)
            throw std::invalid_argument("--simplify needs a tolerance above 0");
        request.coloring.colormap = parse_colormap(text.colormap);
        request.coloring.range = parse_range(text.range);
        if (request.output == "-") {
            if (text.format.empty())
                throw std::invalid_argument("-o - writes to standard output and needs --format glb, gltf, stl, obj or ply");
            request.format = parse_file_format(text.format);
        } else {
            if (!text.format.empty())
                throw std::invalid_argument("--format is for -o - (standard output); a file's extension picks its format");
            file_format_for(request.output);   // an unknown extension is a usage error
        }
        const FileFormat format = request.format ? *request.format : file_format_for(request.output);
        if (request.compress && format != FileFormat::glb)
            throw std::invalid_argument(fmt::format("--compress writes .glb only, not {}", file_format_extension(format)));
    } catch (const UserError& e) {
        throw std::invalid_argument(e.what());
    }
    // More threads than cores would only queue.
    request.threads = std::min(request.threads, tbb::info::default_concurrency());
    if (!text.bounds.empty()) request.bounds = parse_bounds(text.bounds);
    if (!text.slice.empty()) request.slice = parse_slice(text.slice);
    if (!text.gradients.empty()) {
        auto n = parse_double(text.gradients);
        if (!n || *n < 1 || *n != std::floor(*n) || *n > 1e7)
            throw std::invalid_argument(fmt::format("--gradients needs a whole number of vertices, got `{}`", text.gradients));
        request.gradients = static_cast<int>(*n);
    }
}

}  // namespace imp
