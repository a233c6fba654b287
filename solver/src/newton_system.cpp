#include "newton_system.hpp"

namespace rfem {

void NewtonSystem::factor(const BlockJacobian& J, double gamma) {
    n_ = static_cast<int>(J.diag.size());
    gamma_ = gamma;
    aLower_.resize(n_), aDiag_.resize(n_), aUpper_.resize(n_);
    sUpper_.resize(n_), eliminator_.resize(n_), pivotInverses_.resize(n_), work_.resize(n_);
    const double g2 = gamma * gamma;
    Block6 sLower;
    for (int i = 0; i < n_; ++i) {
        aDiag_[i] = J.diag[i].block<6, 6>(6, 0);
        aLower_[i] = J.lower[i].block<6, 6>(6, 0);
        aUpper_[i] = J.upper[i].block<6, 6>(6, 0);
        Block6 sDiag = Block6::Identity() - gamma * J.diag[i].block<6, 6>(6, 6) - g2 * aDiag_[i];
        sUpper_[i] = -gamma * J.upper[i].block<6, 6>(6, 6) - g2 * aUpper_[i];
        if (i > 0) {
            sLower = -gamma * J.lower[i].block<6, 6>(6, 6) - g2 * aLower_[i];
            // eliminate S_{i,i−1} with the previous pivot block: E = S_{i,i−1} P⁻¹
            eliminator_[i] = sLower * pivotInverses_[i - 1];
            sDiag -= eliminator_[i] * sUpper_[i - 1];
        }
        pivotInverses_[i] = sDiag.partialPivLu().inverse();
    }
}

void NewtonSystem::solve(double* b) const {
    // reduced right-hand side r_i = b_v,i + γ Σ_j A_ij b_q,j
    for (int i = 0; i < n_; ++i) {
        Eigen::Map<const Eigen::Matrix<double, 6, 1>> bq(b + 12 * i), bv(b + 12 * i + 6);
        Eigen::Matrix<double, 6, 1> r = bv + gamma_ * (aDiag_[i] * bq);
        if (i > 0) r += gamma_ * (aLower_[i] * Eigen::Map<const Eigen::Matrix<double, 6, 1>>(b + 12 * (i - 1)));
        if (i + 1 < n_) r += gamma_ * (aUpper_[i] * Eigen::Map<const Eigen::Matrix<double, 6, 1>>(b + 12 * (i + 1)));
        work_[i] = r;
    }
    // forward elimination, then back substitution: x_v
    for (int i = 1; i < n_; ++i) work_[i] -= eliminator_[i] * work_[i - 1];
    for (int i = n_ - 1; i >= 0; --i) {
        if (i + 1 < n_) work_[i] -= sUpper_[i] * work_[i + 1];
        work_[i] = pivotInverses_[i] * work_[i];
    }
    // x_q = b_q + γ x_v
    for (int i = 0; i < n_; ++i) {
        Eigen::Map<Eigen::Matrix<double, 6, 1>> xq(b + 12 * i), xv(b + 12 * i + 6);
        xq += gamma_ * work_[i];
        xv = work_[i];
    }
}

}  // namespace rfem
