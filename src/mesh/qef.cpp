#include "mesh/qef.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace imp {

void Qef::add(glm::dvec3 point, glm::dvec3 normal) {
    const double length = glm::length(normal);
    if (!(length > 0.0) || !std::isfinite(length)) return;
    const glm::dvec3 n = normal / length;
    const double d = glm::dot(n, point);
    ata_ += glm::outerProduct(n, n);
    atb_ += n * d;
    btb_ += d * d;
    point_sum_ += point;
    ++count_;
}

void Qef::add(const Qef& other) {
    ata_ += other.ata_;
    atb_ += other.atb_;
    btb_ += other.btb_;
    point_sum_ += other.point_sum_;
    count_ += other.count_;
}

glm::dvec3 Qef::mean() const { return count_ > 0 ? point_sum_ / double(count_) : glm::dvec3(0.0); }

double Qef::error_at(glm::dvec3 x) const {
    // x^T A^T A x - 2 x . A^T b + b^T b, never below 0 (rounding may take it there).
    return std::max(0.0, glm::dot(x, ata_ * x) - 2.0 * glm::dot(x, atb_) + btb_);
}

Qef::Solution Qef::solve(glm::dvec3 lo, glm::dvec3 hi, double relative_tolerance) const {
    if (count_ == 0) return {(lo + hi) * 0.5, 0, 0.0};
    const glm::dvec3 c = mean();
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) m(r, k) = ata_[k][r];
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(m);
    const Eigen::Vector3d values = eigen.eigenvalues();   // ascending
    const Eigen::Matrix3d vectors = eigen.eigenvectors();
    // The residual at the mean, r = A^T b - A^T A c; the step from c is the
    // pseudo-inverse of A^T A applied to it, over the directions kept.
    const glm::dvec3 residual = atb_ - ata_ * c;
    const Eigen::Vector3d r(residual.x, residual.y, residual.z);
    const double largest = std::max(values(2), 0.0);
    int rank = 0;
    for (int i = 0; i < 3; ++i) rank += values(i) > relative_tolerance * largest ? 1 : 0;
    auto inside = [&lo, &hi](glm::dvec3 x) {
        return glm::all(glm::greaterThanEqual(x, lo)) && glm::all(glm::lessThanEqual(x, hi));
    };
    // The largest eigenvalues first: rank k keeps the k largest.
    for (int keep = rank; keep > 0; --keep) {
        Eigen::Vector3d step = Eigen::Vector3d::Zero();
        for (int i = 3 - keep; i < 3; ++i) step += vectors.col(i) * (vectors.col(i).dot(r) / values(i));
        const glm::dvec3 x = c + glm::dvec3(step(0), step(1), step(2));
        if (inside(x)) return {x, keep, error_at(x)};
    }
    const glm::dvec3 x = glm::clamp(c, lo, hi);
    return {x, 0, error_at(x)};
}

}  // namespace imp
