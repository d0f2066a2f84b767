#include "froude/overset/interpolation_weights.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace froude::overset {

namespace {

std::vector<scalar> inverse_distance(const Vec3& x, std::span<const Vec3> c) {
    std::vector<scalar> w(c.size());
    scalar scale = 0;
    for (const Vec3& ci : c) scale = std::max(scale, mag(ci - x));
    scalar sum = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
        const scalar d = mag(c[i] - x);
        if (d <= 1e-12 * scale) {  // on a donor's centre: its value
            std::fill(w.begin(), w.end(), 0.0);
            w[i] = 1;
            return w;
        }
        w[i] = 1.0 / d;
        sum += w[i];
    }
    for (auto& wi : w) wi /= sum;
    return w;
}

std::vector<scalar> least_squares(const Vec3& x, std::span<const Vec3> c) {
    // Minimise sum_i s_i^2 (a + g . (x_i - x) - phi_i)^2; the value at x is a = sum_i w_i phi_i
    // with w the first row of the weighted pseudo-inverse. Lengths scaled by the stencil size.
    const auto n = static_cast<Eigen::Index>(c.size());
    scalar h = 0;
    for (const Vec3& ci : c) h = std::max(h, mag(ci - x));
    if (h == 0) return inverse_distance(x, c);
    Eigen::MatrixXd A(n, 4);
    Eigen::VectorXd s(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Vec3 d = (c[static_cast<std::size_t>(i)] - x) / h;
        s(i) = 1.0 / std::max(mag(d), 1e-3);
        A(i, 0) = s(i);
        for (int k = 0; k < 3; ++k) A(i, k + 1) = s(i) * d[k];
    }
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A);
    cod.setThreshold(1e-9);
    if (cod.rank() < 1) return inverse_distance(x, c);
    const Eigen::MatrixXd pinv = cod.pseudoInverse();  // 4 x n
    std::vector<scalar> w(c.size());
    for (Eigen::Index i = 0; i < n; ++i) w[static_cast<std::size_t>(i)] = pinv(0, i) * s(i);
    return w;
}

}  // namespace

WeightMethod weight_method(const std::string& name) {
    if (name == "leastSquares") return WeightMethod::least_squares;
    return WeightMethod::inverse_distance;  // inverseDistance, cellVolumeWeight (the caller checks names)
}

std::vector<scalar> interpolation_weights(WeightMethod method, const Vec3& x, std::span<const Vec3> donor_centres) {
    return method == WeightMethod::least_squares ? least_squares(x, donor_centres) : inverse_distance(x, donor_centres);
}

}  // namespace froude::overset
