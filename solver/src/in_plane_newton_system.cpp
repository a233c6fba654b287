#include "in_plane_newton_system.hpp"

namespace rfem {
namespace {

using Block3 = Eigen::Matrix3d;
template <class Scalar>
using Block3Of = Eigen::Matrix<Scalar, 3, 3>;

inline double pivotSize(double x) { return std::abs(x); }
inline double pivotSize(const std::complex<double>& x) { return std::abs(x.real()) + std::abs(x.imag()); }

// Gauss–Jordan with partial pivoting (as newton_system.cpp's 6×6 one): the pivots of S may be
// far from diagonally dominant where c² K ≫ I
template <class Scalar>
Block3Of<Scalar> inverse3(Block3Of<Scalar> M) {
    Block3Of<Scalar> X = Block3Of<Scalar>::Identity();
    for (int c = 0; c < 3; ++c) {
        int pivot = c;
        for (int r = c + 1; r < 3; ++r)
            if (pivotSize(M(r, c)) > pivotSize(M(pivot, c))) pivot = r;
        if (pivot != c) {
            M.row(c).swap(M.row(pivot));
            X.row(c).swap(X.row(pivot));
        }
        const Scalar scale = Scalar(1.0) / M(c, c);
        M.row(c) *= scale;
        X.row(c) *= scale;
        for (int r = 0; r < 3; ++r) {
            if (r == c) continue;
            const Scalar f = M(r, c);
            M.row(r) -= f * M.row(c);
            X.row(r) -= f * X.row(c);
        }
    }
    return X;
}

// A = ∂q̈/∂q (col0 = 0) or D = ∂q̈/∂q̇ (col0 = 6) in 3×3 blocks per RFE: RFE k = 2b + h is
// half h of pair b, its q̈ rows 6 + 3h of the pair's block, its q (q̇) columns col0 + 3h
struct Tridiagonal3 {
    std::vector<Block3> lower, diag, upper;
};

void splitPairs(const BlockJacobian& J, int col0, Tridiagonal3& t) {
    const int pairs = static_cast<int>(J.diag.size()), n = 2 * pairs;
    t.lower.resize(n), t.diag.resize(n), t.upper.resize(n);
    for (int k = 0; k < n; ++k) {
        const int b = k / 2, h = k % 2;
        t.diag[k] = J.diag[b].block<3, 3>(6 + 3 * h, col0 + 3 * h);
        if (h == 1) t.lower[k] = J.diag[b].block<3, 3>(9, col0);
        else t.lower[k] = b > 0 ? Block3(J.lower[b].block<3, 3>(6, col0 + 3)) : Block3::Zero();
        if (h == 0) t.upper[k] = J.diag[b].block<3, 3>(6, col0 + 3);
        else t.upper[k] = b + 1 < pairs ? Block3(J.upper[b].block<3, 3>(9, col0)) : Block3::Zero();
    }
}

// the block LU of S = I − c1 D − c2 A: S_{k,k+1}, E_k = S_{k,k−1} P_{k−1}⁻¹ and P_k⁻¹
template <class Scalar>
struct BlockLu3 {
    std::vector<Block3Of<Scalar>> sUpper, eliminator, pivotInverses;

    void factor(const Tridiagonal3& A, const Tridiagonal3& D, Scalar c1, Scalar c2) {
        const size_t n = A.diag.size();
        sUpper.resize(n), eliminator.resize(n), pivotInverses.resize(n);
        auto s = [&](const Block3& d, const Block3& a) -> Block3Of<Scalar> {
            return -c1 * d.template cast<Scalar>() - c2 * a.template cast<Scalar>();
        };
        for (size_t k = 0; k < n; ++k) {
            Block3Of<Scalar> sDiag = Block3Of<Scalar>::Identity() + s(D.diag[k], A.diag[k]);
            sUpper[k] = s(D.upper[k], A.upper[k]);
            if (k > 0) {
                eliminator[k] = s(D.lower[k], A.lower[k]) * pivotInverses[k - 1];
                sDiag -= eliminator[k] * sUpper[k - 1];
            }
            pivotInverses[k] = inverse3(sDiag);
        }
    }
};

// the q entries of RFE k in a planar view's state (12 per pair): the v entries are 6 further
inline int stateOffset(int k) { return 12 * (k / 2) + 3 * (k % 2); }
static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "a vector of Vec3 is read as contiguous doubles");

// [[Mr, −Mi], [Mi, Mr]]
Eigen::Matrix<double, 6, 6> realForm(const Block3Of<std::complex<double>>& M) {
    Eigen::Matrix<double, 6, 6> R;
    R << M.real(), -M.imag(), M.imag(), M.real();
    return R;
}

}  // namespace

void InPlaneNewtonSystem::factor(const BlockJacobian& J, double c1, double c2) {
    Tridiagonal3 A, D;
    splitPairs(J, 0, A);
    splitPairs(J, 6, D);
    n_ = static_cast<int>(A.diag.size());
    gamma_ = c1;
    BlockLu3<double> lu;
    lu.factor(A, D, c1, c2);
    sUpper_.swap(lu.sUpper), eliminator_.swap(lu.eliminator), pivotInverses_.swap(lu.pivotInverses);
    aLower_.swap(A.lower), aDiag_.swap(A.diag), aUpper_.swap(A.upper);
    work_.resize(n_);
}

void InPlaneNewtonSystem::solveBlocks(double* r) const {
    auto x = [r](int k) { return Eigen::Map<Vec3>(r + 3 * k); };
    for (int k = 1; k < n_; ++k) x(k) -= eliminator_[k] * x(k - 1);
    x(n_ - 1) = pivotInverses_[n_ - 1] * x(n_ - 1);
    for (int k = n_ - 2; k >= 0; --k) x(k) = pivotInverses_[k] * (x(k) - sUpper_[k] * x(k + 1));
}

void InPlaneNewtonSystem::solveReduced(double* r) const {
    if (n_ > 0) solveBlocks(r);  // in place: the reduced vector holds RFE k at 3k already
}

void InPlaneNewtonSystem::solveFirstOrder(double* b) const {
    if (n_ == 0) return;
    // as NewtonSystem::solveFirstOrder: S x_v = b_v + γ A b_q, x_q = b_q + γ x_v
    for (int k = 0; k < n_; ++k) {
        Vec3 aq = aDiag_[k] * Eigen::Map<const Vec3>(b + stateOffset(k));
        if (k > 0) aq += aLower_[k] * Eigen::Map<const Vec3>(b + stateOffset(k - 1));
        if (k + 1 < n_) aq += aUpper_[k] * Eigen::Map<const Vec3>(b + stateOffset(k + 1));
        work_[k] = Eigen::Map<const Vec3>(b + stateOffset(k) + 6) + gamma_ * aq;
    }
    solveBlocks(work_.front().data());  // Vec3s lie contiguously: 3 doubles each
    for (int k = 0; k < n_; ++k) {
        Eigen::Map<Vec3>(b + stateOffset(k)) += gamma_ * work_[k];
        Eigen::Map<Vec3>(b + stateOffset(k) + 6) = work_[k];
    }
}

void InPlaneComplexNewtonSystem::factor(const BlockJacobian& J, std::complex<double> c1, std::complex<double> c2) {
    Tridiagonal3 A, D;
    splitPairs(J, 0, A);
    splitPairs(J, 6, D);
    n_ = static_cast<int>(A.diag.size());
    gamma_ = c1;
    BlockLu3<std::complex<double>> lu;
    lu.factor(A, D, c1, c2);
    sUpper_.resize(n_), eliminator_.resize(n_), pivotInverses_.resize(n_);
    for (int k = 0; k < n_; ++k) {
        sUpper_[k] = realForm(lu.sUpper[k]);
        eliminator_[k] = k > 0 ? realForm(lu.eliminator[k]) : Block6::Zero();
        pivotInverses_[k] = realForm(lu.pivotInverses[k]);
    }
    aLower_.swap(A.lower), aDiag_.swap(A.diag), aUpper_.swap(A.upper);
    work_.resize(n_);
}

void InPlaneComplexNewtonSystem::solveBlocks() const {
    std::vector<Vec6>& x = work_;
    for (int k = 1; k < n_; ++k) x[k] -= eliminator_[k] * x[k - 1];
    x[n_ - 1] = pivotInverses_[n_ - 1] * x[n_ - 1];
    for (int k = n_ - 2; k >= 0; --k) x[k] = pivotInverses_[k] * (x[k] - sUpper_[k] * x[k + 1]);
}

void InPlaneComplexNewtonSystem::solveReduced(double* re, double* im) const {
    if (n_ == 0) return;
    for (int k = 0; k < n_; ++k) {
        work_[k].head<3>() = Eigen::Map<const Eigen::Vector3d>(re + 3 * k);
        work_[k].tail<3>() = Eigen::Map<const Eigen::Vector3d>(im + 3 * k);
    }
    solveBlocks();
    for (int k = 0; k < n_; ++k) {
        Eigen::Map<Eigen::Vector3d>(re + 3 * k) = work_[k].head<3>();
        Eigen::Map<Eigen::Vector3d>(im + 3 * k) = work_[k].tail<3>();
    }
}

void solveReducedTogether(const InPlaneNewtonSystem& real, double* r, const InPlaneComplexNewtonSystem& complex,
                          double* re, double* im) {
    const int n = real.n_;
    if (n == 0 || complex.n_ != n) {
        real.solveReduced(r);
        complex.solveReduced(re, im);
        return;
    }
    using Vec3 = Eigen::Vector3d;
    using Vec6 = InPlaneComplexNewtonSystem::Vec6;
    auto x = [r](int k) { return Eigen::Map<Vec3>(r + 3 * k); };
    auto scatter = [&](int k, const Vec6& v) {
        Eigen::Map<Vec3>(re + 3 * k) = v.head<3>();
        Eigen::Map<Vec3>(im + 3 * k) = v.tail<3>();
    };
    // [Re; Im] gathered in a pass of its own: built in place and read at once, the 6-vectors would
    // be loaded from stores still in flight (a stall at every RFE of the recurrence)
    std::vector<Vec6>& z = complex.work_;
    for (int k = 0; k < n; ++k) {
        z[k].head<3>() = Eigen::Map<const Vec3>(re + 3 * k);
        z[k].tail<3>() = Eigen::Map<const Vec3>(im + 3 * k);
    }
    for (int k = 1; k < n; ++k) {
        x(k) -= real.eliminator_[k] * x(k - 1);
        z[k] -= complex.eliminator_[k] * z[k - 1];
    }
    x(n - 1) = real.pivotInverses_[n - 1] * x(n - 1);
    z[n - 1] = complex.pivotInverses_[n - 1] * z[n - 1];
    scatter(n - 1, z[n - 1]);
    for (int k = n - 2; k >= 0; --k) {
        x(k) = real.pivotInverses_[k] * (x(k) - real.sUpper_[k] * x(k + 1));
        z[k] = complex.pivotInverses_[k] * (z[k] - complex.sUpper_[k] * z[k + 1]);
        scatter(k, z[k]);
    }
}

void InPlaneComplexNewtonSystem::solveFirstOrder(double* re, double* im) const {
    if (n_ == 0) return;
    using Vec3 = Eigen::Vector3d;
    const double gr = gamma_.real(), gi = gamma_.imag();
    for (int k = 0; k < n_; ++k) {
        const int at = stateOffset(k);
        Vec3 ar = aDiag_[k] * Eigen::Map<const Vec3>(re + at), ai = aDiag_[k] * Eigen::Map<const Vec3>(im + at);
        if (k > 0) {
            ar += aLower_[k] * Eigen::Map<const Vec3>(re + stateOffset(k - 1));
            ai += aLower_[k] * Eigen::Map<const Vec3>(im + stateOffset(k - 1));
        }
        if (k + 1 < n_) {
            ar += aUpper_[k] * Eigen::Map<const Vec3>(re + stateOffset(k + 1));
            ai += aUpper_[k] * Eigen::Map<const Vec3>(im + stateOffset(k + 1));
        }
        work_[k].head<3>() = Eigen::Map<const Vec3>(re + at + 6) + gr * ar - gi * ai;
        work_[k].tail<3>() = Eigen::Map<const Vec3>(im + at + 6) + gr * ai + gi * ar;
    }
    solveBlocks();
    for (int k = 0; k < n_; ++k) {
        const int at = stateOffset(k);
        const Vec3 xr = work_[k].head<3>(), xi = work_[k].tail<3>();
        Eigen::Map<Vec3>(re + at) += gr * xr - gi * xi;
        Eigen::Map<Vec3>(im + at) += gr * xi + gi * xr;
        Eigen::Map<Vec3>(re + at + 6) = xr;
        Eigen::Map<Vec3>(im + at + 6) = xi;
    }
}

}  // namespace rfem
