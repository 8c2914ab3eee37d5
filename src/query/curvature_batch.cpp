#include "query/curvature_batch.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "query/tape_cache.hpp"

namespace imp {

namespace {

template <class Point>
std::vector<std::optional<Curvatures>> evaluate(const Shape& s, std::span<const Point> points) {
    std::vector<std::optional<Curvatures>> out(points.size());
    if (points.empty()) return out;
    const auto tape = tape_for(s);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 512),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          JetEvaluator eval(*tape);
                          for (std::size_t i = range.begin(); i != range.end(); ++i) {
                              const glm::dvec3 p(points[i]);
                              const auto c = curvatures_from_jet(eval.eval(p), p);
                              if (c) out[i] = *c;
                          }
                      });
    return out;
}

}  // namespace

std::vector<std::optional<Curvatures>> curvatures_at(const Shape& s,
                                                     std::span<const glm::dvec3> points) {
    return evaluate(s, points);
}

std::vector<std::optional<Curvatures>> curvatures_at(const Shape& s,
                                                     std::span<const glm::vec3> points) {
    return evaluate(s, points);
}

}  // namespace imp
