// The Newton matrix of implicit methods, I − γJ, solved with the structure of the equations:
// with J = [[0, I], [A, D]] per RFE (A = ∂q̈/∂q, D = ∂q̈/∂q̇, both block tridiagonal), the
// 12n system reduces to the 6n block-tridiagonal S = I − γD − γ²A, solved by block LU (the
// Thomas algorithm on 6×6 blocks). Cost O(n) with small constants, unlike a general band LU.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "rfem/model.hpp"

namespace rfem {

class NewtonSystem {
public:
    /// Factors I − γJ for the Jacobian blocks `J` of Model::stateJacobian.
    void factor(const BlockJacobian& J, double gamma);
    /// Solves (I − γJ) x = b in place (b: 12n, interleaved state order).
    void solve(double* b) const;

private:
    using Block6 = Eigen::Matrix<double, 6, 6>;
    double gamma_ = 0.0;
    int n_ = 0;
    std::vector<Block6> aLower_, aDiag_, aUpper_;       // A = ∂q̈/∂q by blocks
    std::vector<Block6> sUpper_, eliminator_;            // S_{i,i+1} and S_{i,i−1} P_{i−1}⁻¹
    std::vector<Block6> pivotInverses_;                  // P_i⁻¹, P_i = S_ii − eliminator_i S_{i−1,i}
    mutable std::vector<Eigen::Matrix<double, 6, 1>> work_;
};

}  // namespace rfem
