#include "dense_spectrum.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace rfem {

bool generalEigenvalues(const Eigen::MatrixXd& A, Eigen::VectorXcd& values) {
    const Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
    if (es.info() != Eigen::Success) return false;
    values = es.eigenvalues();
    return true;
}

bool symmetricEigen(const Eigen::MatrixXd& A, Eigen::VectorXd& values, Eigen::MatrixXd& vectors) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A);
    if (es.info() != Eigen::Success) return false;
    values = es.eigenvalues();
    vectors = es.eigenvectors();
    return true;
}

// With M = L Lᵀ, K x = λ M x is C y = λ y for C = L⁻¹ K L⁻ᵀ and x = L⁻ᵀ y (what Eigen's
// generalised solver does, here on the one symmetric solver this file instantiates).
bool generalizedSymmetricEigen(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M, Eigen::VectorXd& values,
                               Eigen::MatrixXd& vectors) {
    const Eigen::LLT<Eigen::MatrixXd> llt(M);
    if (llt.info() != Eigen::Success) return false;
    Eigen::MatrixXd C = K.selfadjointView<Eigen::Lower>();
    llt.matrixL().solveInPlace(C);
    C.transposeInPlace();
    llt.matrixL().solveInPlace(C);  // L⁻¹ (L⁻¹ K)ᵀ = L⁻¹ K L⁻ᵀ, K symmetric
    Eigen::MatrixXd Y;
    if (!symmetricEigen(C, values, Y)) return false;
    llt.matrixU().solveInPlace(Y);  // x = L⁻ᵀ y
    vectors = Y;
    return true;
}

}  // namespace rfem
