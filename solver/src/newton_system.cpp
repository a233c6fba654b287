#include "newton_system.hpp"

namespace rfem {

void NewtonSystem::factor(const BlockJacobian& J, double c1, double c2) {
    n_ = static_cast<int>(J.diag.size());
    c1_ = c1;
    aLower_.resize(n_), aDiag_.resize(n_), aUpper_.resize(n_);
    sUpper_.resize(n_), eliminator_.resize(n_), pivotInverses_.resize(n_), work_.resize(n_);
    for (int i = 0; i < n_; ++i) {
        aDiag_[i] = J.diag[i].block<6, 6>(6, 0);
        aLower_[i] = J.lower[i].block<6, 6>(6, 0);
        aUpper_[i] = J.upper[i].block<6, 6>(6, 0);
        Block6 sDiag = Block6::Identity() - c1 * J.diag[i].block<6, 6>(6, 6) - c2 * aDiag_[i];
        sUpper_[i] = -c1 * J.upper[i].block<6, 6>(6, 6) - c2 * aUpper_[i];
        if (i > 0) {
            const Block6 sLower = -c1 * J.lower[i].block<6, 6>(6, 6) - c2 * aLower_[i];
            // eliminate S_{i,i−1} with the previous pivot block: E = S_{i,i−1} P⁻¹
            eliminator_[i] = sLower * pivotInverses_[i - 1];
            sDiag -= eliminator_[i] * sUpper_[i - 1];
        }
        pivotInverses_[i] = sDiag.partialPivLu().inverse();
    }
}

void NewtonSystem::solveBlocks(std::vector<Vec6>& x) const {
    for (int i = 1; i < n_; ++i) x[i] -= eliminator_[i] * x[i - 1];
    for (int i = n_ - 1; i >= 0; --i) {
        if (i + 1 < n_) x[i] -= sUpper_[i] * x[i + 1];
        x[i] = pivotInverses_[i] * x[i];
    }
}

void NewtonSystem::solveReduced(double* r) const {
    for (int i = 0; i < n_; ++i) work_[i] = Eigen::Map<const Vec6>(r + 6 * i);
    solveBlocks(work_);
    for (int i = 0; i < n_; ++i) Eigen::Map<Vec6>(r + 6 * i) = work_[i];
}

void NewtonSystem::solveFirstOrder(double* b) const {
    // x_q − γ x_v = b_q and x_v − γ(A x_q + D x_v) = b_v give S x_v = b_v + γ A b_q
    const double gamma = c1_;
    for (int i = 0; i < n_; ++i) {
        Vec6 r = Eigen::Map<const Vec6>(b + 12 * i + 6) + gamma * (aDiag_[i] * Eigen::Map<const Vec6>(b + 12 * i));
        if (i > 0) r += gamma * (aLower_[i] * Eigen::Map<const Vec6>(b + 12 * (i - 1)));
        if (i + 1 < n_) r += gamma * (aUpper_[i] * Eigen::Map<const Vec6>(b + 12 * (i + 1)));
        work_[i] = r;
    }
    solveBlocks(work_);
    for (int i = 0; i < n_; ++i) {
        Eigen::Map<Vec6>(b + 12 * i) += gamma * work_[i];  // x_q = b_q + γ x_v
        Eigen::Map<Vec6>(b + 12 * i + 6) = work_[i];
    }
}

}  // namespace rfem
