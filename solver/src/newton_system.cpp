#include "newton_system.hpp"

#include <cmath>
#include <utility>

#include "packet_pair.hpp"

namespace rfem {
namespace {

using Block6 = NewtonSystem::Block6;
using Vec6 = NewtonSystem::Vec6;

// The inverse of a 6×6 block by Gauss–Jordan elimination with partial pivoting: Eigen's general
// LU pays a blocked algorithm's overhead at this size (for complex blocks ~20× the flops).
// (The complex matrices are factored on split parts: split_complex_block_lu.hpp.)
// In place (6 columns, not [A | I]'s 12): after step c, column c holds the column of the inverse
// that [A | I] turns from a unit vector then, by the same operations on the same numbers (its
// unit and zeros written first), so the values are the augmented form's; the row swaps are
// undone on the columns at the end. Each row is three packets, updated whole; the unit and the
// zeros go into their lanes by register moves (packet_pair.hpp's setLane): written to memory one
// by one, each was read back at once as part of its packet, a stalled load (the real LU took 1.7×
// its share of instructions in time at n = 60).
Block6 inverse6(const Block6& A) {
    Pair m[6][3];
    for (int r = 0; r < 6; ++r)
        for (int k = 0; k < 3; ++k) m[r][k] = gatherPair(&A(r, 2 * k), &A(r, 2 * k + 1));
    auto at = [&](int r, int c) { return m[r][c / 2][c % 2]; };
    int swappedWith[6];
#pragma GCC unroll 6
    for (int c = 0; c < 6; ++c) {
        int pivot = c;
        for (int r = c + 1; r < 6; ++r)
            if (std::abs(at(r, c)) > std::abs(at(pivot, c))) pivot = r;
        swappedWith[c] = pivot;
        if (pivot != c)
            for (int k = 0; k < 3; ++k) std::swap(m[c][k], m[pivot][k]);
        const Pair scale = Pair::Constant(1.0 / at(c, c));
        m[c][c / 2] = setLane(m[c][c / 2], c % 2, 1.0);
        for (int k = 0; k < 3; ++k) m[c][k] *= scale;
        const Pair pivotRow[3] = {m[c][0], m[c][1], m[c][2]};
#pragma GCC unroll 6
        for (int r = 0; r < 6; ++r) {
            if (r == c) continue;
            const Pair f = Pair::Constant(at(r, c));
            m[r][c / 2] = setLane(m[r][c / 2], c % 2, 0.0);
            for (int k = 0; k < 3; ++k) m[r][k] -= f * pivotRow[k];
        }
    }
    // the row swaps undone on the columns, last first: column j of the inverse is m's column[j]
    int column[6] = {0, 1, 2, 3, 4, 5};
    for (int c = 5; c >= 0; --c) std::swap(column[c], column[swappedWith[c]]);
    Block6 inverse;
    for (int j = 0; j < 6; ++j)
        for (int r = 0; r < 6; ++r) inverse(r, j) = at(r, column[j]);
    return inverse;
}

// Block LU of S = I − c1 D − c2 A in the scalar type of c1, c2: the blocks S_{i,i+1}, the
// eliminators S_{i,i−1} P_{i−1}⁻¹ and the inverse pivots P_i⁻¹, P_i = S_ii − E_i S_{i−1,i}.
template <class Scalar>
struct BlockLu {
    using Block = Eigen::Matrix<Scalar, 6, 6>;
    std::vector<Block> sUpper, eliminator, pivotInverses;

    void factor(const BlockJacobian& J, Scalar c1, Scalar c2) {
        const size_t n = J.diag.size();
        sUpper.resize(n), eliminator.resize(n), pivotInverses.resize(n);
        auto s = [&](const Eigen::Matrix<double, 12, 12>& b) -> Block {
            return -c1 * b.block<6, 6>(6, 6).template cast<Scalar>() - c2 * b.block<6, 6>(6, 0).template cast<Scalar>();
        };
        for (size_t i = 0; i < n; ++i) {
            Block sDiag = Block::Identity() + s(J.diag[i]);
            sUpper[i] = s(J.upper[i]);
            if (i > 0) {
                eliminator[i] = s(J.lower[i]) * pivotInverses[i - 1];
                sDiag -= eliminator[i] * sUpper[i - 1];
            }
            pivotInverses[i] = inverse6(sDiag);
        }
    }
};

void copyStiffness(const BlockJacobian& J, std::vector<Block6>& lower, std::vector<Block6>& diag,
                   std::vector<Block6>& upper) {
    const size_t n = J.diag.size();
    lower.resize(n), diag.resize(n), upper.resize(n);
    for (size_t i = 0; i < n; ++i) {
        diag[i] = J.diag[i].block<6, 6>(6, 0);
        lower[i] = J.lower[i].block<6, 6>(6, 0);
        upper[i] = J.upper[i].block<6, 6>(6, 0);
    }
}

}  // namespace

void NewtonSystem::factor(const BlockJacobian& J, double c1, double c2) {
    inPlane_ = J.rfesPerBlock == 2;
    if (inPlane_) return inPlaneSystem_.factor(J, c1, c2);
    n_ = static_cast<int>(J.diag.size());
    c1_ = c1;
    BlockLu<double> lu;
    lu.factor(J, c1, c2);
    sUpper_.swap(lu.sUpper), eliminator_.swap(lu.eliminator), pivotInverses_.swap(lu.pivotInverses);
    work_.resize(n_);
}

void NewtonSystem::factorFirstOrder(const BlockJacobian& J, double gamma) {
    factor(J, gamma, gamma * gamma);
    if (!inPlane_) copyStiffness(J, aLower_, aDiag_, aUpper_);
}

void NewtonSystem::solveBlocks(std::vector<Vec6>& x) const {
    for (int i = 1; i < n_; ++i) x[i] -= eliminator_[i] * x[i - 1];
    for (int i = n_ - 1; i >= 0; --i) {
        if (i + 1 < n_) x[i] -= sUpper_[i] * x[i + 1];
        x[i] = pivotInverses_[i] * x[i];
    }
}

void NewtonSystem::solveReduced(double* r) const {
    if (inPlane_) return inPlaneSystem_.solveReduced(r);
    for (int i = 0; i < n_; ++i) work_[i] = Eigen::Map<const Vec6>(r + 6 * i);
    solveBlocks(work_);
    for (int i = 0; i < n_; ++i) Eigen::Map<Vec6>(r + 6 * i) = work_[i];
}

void NewtonSystem::solveFirstOrder(double* b) const {
    if (inPlane_) return inPlaneSystem_.solveFirstOrder(b);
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

void ComplexNewtonSystem::factor(const BlockJacobian& J, std::complex<double> c1, std::complex<double> c2) {
    inPlane_ = J.rfesPerBlock == 2;
    if (inPlane_) return inPlaneSystem_.factor(J, c1, c2);
    n_ = static_cast<int>(J.diag.size());
    gamma_ = c1;
    // split_complex_block_lu.hpp: the complex LU on real and imaginary parts apart
    SplitComplexBlockLu lu;
    lu.sUpper.swap(sUpper_), lu.eliminator.swap(eliminator_), lu.pivotInverses.swap(pivotInverses_);  // reuse storage
    lu.factor(J, c1, c2);
    sUpper_.swap(lu.sUpper), eliminator_.swap(lu.eliminator), pivotInverses_.swap(lu.pivotInverses);
    workRe_.resize(n_), workIm_.resize(n_);
}

void ComplexNewtonSystem::factorFirstOrder(const BlockJacobian& J, std::complex<double> gamma) {
    factor(J, gamma, gamma * gamma);
    if (!inPlane_) copyStiffness(J, aLower_, aDiag_, aUpper_);
}

void ComplexNewtonSystem::solveBlocks(std::vector<Vec6>& xr, std::vector<Vec6>& xi) const {
    // x ← x − M y and x ← M x with M = Mr + i Mi, four real products each
    for (int i = 1; i < n_; ++i) {
        const Split& E = eliminator_[i];
        xr[i] -= E.re * xr[i - 1] - E.im * xi[i - 1];
        xi[i] -= E.re * xi[i - 1] + E.im * xr[i - 1];
    }
    for (int i = n_ - 1; i >= 0; --i) {
        if (i + 1 < n_) {
            const Split& U = sUpper_[i];
            xr[i] -= U.re * xr[i + 1] - U.im * xi[i + 1];
            xi[i] -= U.re * xi[i + 1] + U.im * xr[i + 1];
        }
        const Split& P = pivotInverses_[i];
        const Vec6 r = P.re * xr[i] - P.im * xi[i];
        xi[i] = P.re * xi[i] + P.im * xr[i];
        xr[i] = r;
    }
}

void solveReducedTogether(const NewtonSystem& real, double* r, const ComplexNewtonSystem& complex, double* re,
                          double* im) {
    if (real.inPlane_ && complex.inPlane_) return solveReducedTogether(real.inPlaneSystem_, r, complex.inPlaneSystem_, re, im);
    real.solveReduced(r);
    complex.solveReduced(re, im);
}

void ComplexNewtonSystem::solveReduced(double* re, double* im) const {
    if (inPlane_) return inPlaneSystem_.solveReduced(re, im);
    for (int i = 0; i < n_; ++i) {
        workRe_[i] = Eigen::Map<const Vec6>(re + 6 * i);
        workIm_[i] = Eigen::Map<const Vec6>(im + 6 * i);
    }
    solveBlocks(workRe_, workIm_);
    for (int i = 0; i < n_; ++i) {
        Eigen::Map<Vec6>(re + 6 * i) = workRe_[i];
        Eigen::Map<Vec6>(im + 6 * i) = workIm_[i];
    }
}

void ComplexNewtonSystem::solveFirstOrder(double* re, double* im) const {
    if (inPlane_) return inPlaneSystem_.solveFirstOrder(re, im);
    // as NewtonSystem::solveFirstOrder: S x_v = b_v + γ A b_q, x_q = b_q + γ x_v, in complex γ
    const double gr = gamma_.real(), gi = gamma_.imag();
    for (int i = 0; i < n_; ++i) {
        Vec6 ar = aDiag_[i] * Eigen::Map<const Vec6>(re + 12 * i);  // A b_q, real and imaginary parts
        Vec6 ai = aDiag_[i] * Eigen::Map<const Vec6>(im + 12 * i);
        if (i > 0) {
            ar += aLower_[i] * Eigen::Map<const Vec6>(re + 12 * (i - 1));
            ai += aLower_[i] * Eigen::Map<const Vec6>(im + 12 * (i - 1));
        }
        if (i + 1 < n_) {
            ar += aUpper_[i] * Eigen::Map<const Vec6>(re + 12 * (i + 1));
            ai += aUpper_[i] * Eigen::Map<const Vec6>(im + 12 * (i + 1));
        }
        workRe_[i] = Eigen::Map<const Vec6>(re + 12 * i + 6) + gr * ar - gi * ai;
        workIm_[i] = Eigen::Map<const Vec6>(im + 12 * i + 6) + gr * ai + gi * ar;
    }
    solveBlocks(workRe_, workIm_);
    for (int i = 0; i < n_; ++i) {
        Eigen::Map<Vec6>(re + 12 * i) += gr * workRe_[i] - gi * workIm_[i];
        Eigen::Map<Vec6>(im + 12 * i) += gr * workIm_[i] + gi * workRe_[i];
        Eigen::Map<Vec6>(re + 12 * i + 6) = workRe_[i];
        Eigen::Map<Vec6>(im + 12 * i + 6) = workIm_[i];
    }
}

}  // namespace rfem
