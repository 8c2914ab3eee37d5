#include "mesh/qef.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace imp {

void Qef::add(glm::dvec3 point, glm::dvec3 normal) {
    const double length = glm::length(normal);
    point_sum_ += point;
    ++count_;
    // Without a normal the crossing still counts towards the mean, which is where the
    // vertex goes when no plane is known.
    if (!(length > 0.0) || !std::isfinite(length)) return;
    const glm::dvec3 n = normal / length;
    const double d = glm::dot(n, point);
    ata_ += glm::outerProduct(n, n);
    normal_sum_ += n;
    atb_ += n * d;
    btb_ += d * d;
}

void Qef::add_unit(glm::dvec3 point, glm::dvec3 n) {
    point_sum_ += point;
    ++count_;
    if (n == glm::dvec3(0.0)) return;
    const double d = glm::dot(n, point);
    ata_ += glm::outerProduct(n, n);
    normal_sum_ += n;
    atb_ += n * d;
    btb_ += d * d;
}

void Qef::add(const Qef& other) {
    ata_ += other.ata_;
    atb_ += other.atb_;
    btb_ += other.btb_;
    point_sum_ += other.point_sum_;
    normal_sum_ += other.normal_sum_;
    count_ += other.count_;
}

glm::dvec3 Qef::mean() const { return count_ > 0 ? point_sum_ / double(count_) : glm::dvec3(0.0); }

double Qef::error_at(glm::dvec3 x) const {
    // x^T A^T A x - 2 x . A^T b + b^T b, never below 0 (rounding may take it there).
    return std::max(0.0, glm::dot(x, ata_ * x) - 2.0 * glm::dot(x, atb_) + btb_);
}

Qef::Spectrum Qef::decompose(double relative_tolerance) const {
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) m(r, k) = ata_[k][r];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(m);
    const Eigen::Vector3d values = eigen.eigenvalues();   // ascending
    const Eigen::Matrix3d vectors = eigen.eigenvectors();
    Spectrum s;
    s.largest = std::max(values(2), 0.0);
    for (int i = 0; i < 3; ++i) {
        s.values[i] = values(i);
        s.vectors[i] = glm::dvec3(vectors(0, i), vectors(1, i), vectors(2, i));
        s.rank += values(i) > relative_tolerance * s.largest ? 1 : 0;
    }
    return s;
}

glm::dvec3 Qef::unbounded_from(glm::dvec3 anchor, const Spectrum& s) const {
    // The residual at the anchor, r = A^T b - A^T A x0; the step from x0 is the
    // pseudo-inverse of A^T A applied to it, over the directions kept (the last rank).
    const glm::dvec3 r = atb_ - ata_ * anchor;
    glm::dvec3 step(0.0);
    for (int i = 3 - s.rank; i < 3; ++i) step += s.vectors[i] * (glm::dot(s.vectors[i], r) / s.values[i]);
    return anchor + step;
}

Qef::Solution Qef::nearest(glm::dvec3 from, double relative_tolerance) const {
    if (count_ == 0) return {from, 0, 0.0};
    const Spectrum spectrum = decompose(relative_tolerance);
    const glm::dvec3 fit = unbounded_from(from, spectrum);
    return {fit, spectrum.rank, error_at(fit)};
}

glm::dvec3 Qef::free_direction(double relative_tolerance) const {
    return decompose(relative_tolerance).vectors[0];
}

Qef::Solution Qef::solve(glm::dvec3 lo, glm::dvec3 hi, double relative_tolerance) const {
    if (count_ == 0) return {(lo + hi) * 0.5, 0, 0.0};
    const glm::dvec3 c = mean();
    auto inside = [&lo, &hi](glm::dvec3 x) {
        return glm::all(glm::greaterThanEqual(x, lo)) && glm::all(glm::lessThanEqual(x, hi));
    };
    // Most cells hold one smooth sheet, whose normals all but agree: the normals' mean
    // direction u, refined by a power step, then carries almost all of A^T A. Where the
    // rest, trace - u.Au, is within the tolerance of u.Au, the other two eigenvalues
    // surely are, and the fit is the plane along u, without the eigensolver.
    const double trace = ata_[0][0] + ata_[1][1] + ata_[2][2];
    if (glm::length(normal_sum_) > 0.0) {
        glm::dvec3 u = glm::normalize(ata_ * glm::normalize(normal_sum_));
        const double along = glm::dot(u, ata_ * u);
        if (along > 0.0 && trace - along <= relative_tolerance * along) {
            const glm::dvec3 fit = c + u * (glm::dot(u, atb_ - ata_ * c) / along);
            if (inside(fit)) return {fit, 1, error_at(fit)};
        }
    }
    const Spectrum spectrum = decompose(relative_tolerance);
    if (spectrum.rank == 0) {
        const glm::dvec3 x = glm::clamp(c, lo, hi);
        return {x, 0, error_at(x)};
    }
    const glm::dvec3 fit = unbounded_from(c, spectrum);
    if (inside(fit)) return {fit, spectrum.rank, error_at(fit)};
    const int rank = spectrum.rank;
    const double largest = spectrum.largest;

    // Outside the box, the best point inside it: the minimum of the kept directions'
    // error about the fit, with a whisper of distance to the mean so that the other
    // directions have one, over the box's faces, edges and corners.
    glm::dmat3 kept(0.0);
    for (int i = 3 - rank; i < 3; ++i) kept += spectrum.values[i] * glm::outerProduct(spectrum.vectors[i], spectrum.vectors[i]);
    const double whisper = 1e-6 * largest;
    const glm::dvec3 b = kept * fit + whisper * c;
    kept += glm::dmat3(whisper);
    auto energy = [&](glm::dvec3 x) { return glm::dot(x, kept * x) - 2.0 * glm::dot(b, x); };
    glm::dvec3 best = glm::clamp(c, lo, hi);
    double best_energy = energy(best);
    // Each axis free, or held at the box's low or high side.
    for (int pattern = 1; pattern < 27; ++pattern) {
        int held[3];
        for (int a = 0, p = pattern; a < 3; ++a, p /= 3) held[a] = p % 3;   // 0 free, 1 low, 2 high
        glm::dvec3 x(0.0);
        int free_axes[3];
        int n = 0;
        for (int a = 0; a < 3; ++a) {
            if (held[a] == 0) free_axes[n++] = a;
            else x[a] = held[a] == 1 ? lo[a] : hi[a];
        }
        // The free coordinates solve m_FF x_F = b_F - m_FH x_H.
        double rhs[2] = {0.0, 0.0};
        for (int i = 0; i < n; ++i) {
            rhs[i] = b[free_axes[i]];
            for (int a = 0; a < 3; ++a)
                if (held[a] != 0) rhs[i] -= kept[a][free_axes[i]] * x[a];
        }
        if (n == 1) {
            x[free_axes[0]] = rhs[0] / kept[free_axes[0]][free_axes[0]];
        } else if (n == 2) {
            const int p = free_axes[0], q = free_axes[1];
            const double det = kept[p][p] * kept[q][q] - kept[q][p] * kept[p][q];
            x[p] = (rhs[0] * kept[q][q] - rhs[1] * kept[q][p]) / det;
            x[q] = (rhs[1] * kept[p][p] - rhs[0] * kept[p][q]) / det;
        }
        if (!inside(x)) continue;
        const double e = energy(x);
        if (e < best_energy) {
            best_energy = e;
            best = x;
        }
    }
    return {best, rank, error_at(best), true};
}

}  // namespace imp
