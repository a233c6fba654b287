// Eigenvalues of dense matrices for the analyses (stability, frequencies, equilibrium): Eigen's
// eigensolvers instantiated in this one file, since each instantiation costs tens of seconds of
// compile time in every file that names it.
#pragma once

#include <Eigen/Core>

namespace rfem {

/// The eigenvalues of a general real square matrix, in no particular order; false if the QR
/// iteration failed.
bool generalEigenvalues(const Eigen::MatrixXd& A, Eigen::VectorXcd& values);

/// A = V diag(values) Vᵀ for a symmetric A (only its lower triangle is read), values ascending,
/// V orthonormal; false if the iteration failed.
bool symmetricEigen(const Eigen::MatrixXd& A, Eigen::VectorXd& values, Eigen::MatrixXd& vectors);

/// K x = λ M x for symmetric K and symmetric positive definite M: values ascending, the
/// columns of X M-orthonormal (Xᵀ M X = I); false if M is not positive definite or the
/// iteration failed.
bool generalizedSymmetricEigen(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M, Eigen::VectorXd& values,
                               Eigen::MatrixXd& vectors);

}  // namespace rfem
