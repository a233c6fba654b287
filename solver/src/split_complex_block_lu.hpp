// Block LU of the complex Newton matrix S = I − c1 D − c2 A of the collocation methods (complex
// c1, c2; D = ∂q̈/∂q̇, A = ∂q̈/∂q real, block tridiagonal) on real and imaginary parts held apart:
// every product of two complex 6×6 blocks is four real, vectorised ones, and the pivots are
// inverted by Gauss–Jordan on split rows. With std::complex blocks the same factorisation cost
// several times as many instructions (Eigen does not vectorise complex 6×6 row operations).
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <vector>

#include "rfem/model.hpp"

namespace rfem {

/// A complex 6×6 block as its real and imaginary parts.
struct SplitComplexBlock {
    Eigen::Matrix<double, 6, 6> re, im;
};

/// The factors of S (n blocks): S_{i,i+1}, the eliminators E_i = S_{i,i−1} P_{i−1}⁻¹ and the
/// inverse pivots P_i⁻¹, P_i = S_ii − E_i S_{i−1,i} (partial pivoting within each P_i).
struct SplitComplexBlockLu {
    std::vector<SplitComplexBlock> sUpper, eliminator, pivotInverses;
    void factor(const BlockJacobian& J, std::complex<double> c1, std::complex<double> c2);
};

/// The inverse of a complex 6×6 block M = re + i im by Gauss–Jordan with partial pivoting (pivot
/// size |Re| + |Im|).
SplitComplexBlock inverse(const SplitComplexBlock& M);
/// The same into `out` (which must not be M).
void invert(const SplitComplexBlock& M, SplitComplexBlock& out);

}  // namespace rfem
