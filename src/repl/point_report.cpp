#include "repl/point_report.hpp"

#include <algorithm>
#include <cmath>

#include "eval/value.hpp"
#include "query/curvature.hpp"
#include "query/point_queries.hpp"
#include "tape/evaluators.hpp"

namespace imp {

namespace {

std::string vector_text(glm::dvec3 v) {
    return "[" + format_number(v.x) + ", " + format_number(v.y) + ", " + format_number(v.z) + "]";
}

bool finite(glm::dvec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool finite(const glm::dmat3& m) {
    for (int c = 0; c < 3; ++c)
        if (!finite(m[c])) return false;
    return true;
}

}  // namespace

PointReport point_report(const Tape& tape, glm::dvec3 p) {
    JetEvaluator jets(tape);
    const Jet jet = jets.eval(p);

    PointReport report;
    auto row = [&](std::string label, std::string text) {
        report.rows.push_back({std::move(label), std::move(text)});
    };
    const double f = value(tape, p);
    row("value", std::isnan(f) ? "undefined (the field is not defined here)" : format_number(f));

    // The same tests, in the same order, as the query API makes; spelled shortly here
    // because each row has little room.
    std::string why_no_normal;
    std::string why_no_curvature;
    if (!finite(jet.grad)) {
        why_no_normal = why_no_curvature = "undefined (not differentiable here)";
        row("gradient", why_no_normal);
    } else {
        row("gradient", vector_text(jet.grad));
        if (glm::length(jet.grad) <= kVanishingGradient)
            why_no_normal = why_no_curvature = "undefined (gradient vanishes)";
        else if (!finite(jet.hess))
            why_no_curvature = "undefined (no second derivatives here)";
    }

    QueryResult<glm::dvec3> n = normal(tape, p);
    row("normal", n ? vector_text(*n) : why_no_normal.empty() ? "undefined" : why_no_normal);

    QueryResult<Curvatures> k = curvatures(tape, p);
    if (k) {
        if (k->feature != SurfaceFeature::smooth)
            row("crease", std::string(feature_name(k->feature)) + ": the sharper side's curvatures");
        row("mean curvature H", format_number(k->mean));
        row("Gaussian curvature K", format_number(k->gauss));
        row("principal k1, k2", format_number(k->k1) + ", " + format_number(k->k2));
    } else {
        std::string why = why_no_curvature.empty() ? "undefined" : why_no_curvature;
        row("mean curvature H", why);
        row("Gaussian curvature K", why);
        row("principal k1, k2", why);
    }
    return report;
}

std::string format_point_report(const PointReport& report, std::string_view indent) {
    std::size_t width = 0;
    for (const auto& r : report.rows) width = std::max(width, r.label.size());
    std::string out;
    for (const auto& r : report.rows) {
        out += indent;
        out += r.label;
        out.append(width + 3 - r.label.size(), ' ');
        out += r.text;
        out += '\n';
    }
    return out;
}

}  // namespace imp
