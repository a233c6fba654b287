#include "real_complex_eigen.hpp"

#include <Eigen/LU>
#include <cmath>
#include <complex>

namespace rfem {
namespace {

using Vector3c = Eigen::Matrix<std::complex<double>, 3, 1>;

// A null vector of the rank-2 matrix B: the cross product of the two rows that span its row
// space best (the largest of the three products). Unconjugated (Eigen's cross conjugates
// complex results), it is orthogonal to every row in the bilinear sense r·x = 0, so B x = 0.
template <class Matrix>
auto nullVector(const Matrix& B) {
    using Vector = Eigen::Matrix<typename Matrix::Scalar, 3, 1>;
    Vector best = Vector::Zero();
    double bestNorm = -1.0;
    for (int i = 0; i < 3; ++i) {
        const Vector r1 = B.row(i).transpose(), r2 = B.row((i + 1) % 3).transpose();
        const Vector x(r1[1] * r2[2] - r1[2] * r2[1], r1[2] * r2[0] - r1[0] * r2[2], r1[0] * r2[1] - r1[1] * r2[0]);
        if (x.norm() > bestNorm) best = x, bestNorm = x.norm();
    }
    return Vector(best / bestNorm);
}

}  // namespace

RealComplexEigen realComplexEigen(const Eigen::Matrix3d& M) {
    RealComplexEigen out;
    // characteristic polynomial λ³ − c2 λ² + c1 λ − c0
    const double c2 = M.trace();
    const double c1 = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0) + M(0, 0) * M(2, 2) - M(0, 2) * M(2, 0) +
                      M(1, 1) * M(2, 2) - M(1, 2) * M(2, 1);
    const double c0 = M.determinant();
    // λ = x + c2/3: x³ + P x + Q = 0, one real root when (Q/2)² + (P/3)³ > 0 (Cardano)
    const double P = c1 - c2 * c2 / 3.0, Q = -2.0 * c2 * c2 * c2 / 27.0 + c2 * c1 / 3.0 - c0;
    const double D = 0.25 * Q * Q + P * P * P / 27.0;
    if (D <= 0.0) return out;
    const double s = std::sqrt(D);
    double gamma = std::cbrt(-0.5 * Q + s) + std::cbrt(-0.5 * Q - s) + c2 / 3.0;
    for (int k = 0; k < 3; ++k) {  // Newton on the polynomial: the last digits
        const double p = ((gamma - c2) * gamma + c1) * gamma - c0, dp = (3.0 * gamma - 2.0 * c2) * gamma + c1;
        if (dp != 0.0) gamma -= p / dp;
    }
    // the pair: α + iβ and α − iβ sum to c2 − γ and multiply to c0/γ
    const double alpha = 0.5 * (c2 - gamma), beta2 = c0 / gamma - alpha * alpha;
    if (!(beta2 > 0.0)) return out;
    out.gamma = gamma, out.alpha = alpha, out.beta = std::sqrt(beta2);
    const Eigen::Vector3d v = nullVector(Eigen::Matrix3d(M - gamma * Eigen::Matrix3d::Identity()));
    const std::complex<double> mu(out.alpha, out.beta);
    const Eigen::Matrix3cd B = M.cast<std::complex<double>>() - mu * Eigen::Matrix3cd::Identity();
    const Vector3c w = nullVector(B);
    out.T.col(0) = v;
    out.T.col(1) = w.real();
    out.T.col(2) = w.imag();
    out.ok = true;
    return out;
}

}  // namespace rfem
