// The Newton matrices of implicit methods, solved with the structure of the equations. With
// J = [[0, I], [A, D]] per RFE (A = ∂q̈/∂q, D = ∂q̈/∂q̇, both block tridiagonal), every implicit
// method here needs S = I − c1 D − c2 A (6n, block tridiagonal), solved by block LU (the
// Thomas algorithm on 6×6 blocks): O(n) with small constants, unlike a 12n band LU.
// - BDF and DIRK stages: I − γJ reduces to S with c1 = γ, c2 = γ² (solveFirstOrder);
// - Newmark/HHT: ∂(residual)/∂q̈ is M·S with c1 = (1+α)γ_N h, c2 = (1+α)β h² (solveReduced).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "rfem/model.hpp"

namespace rfem {

class NewtonSystem {
public:
    /// Factors S = I − c1 D − c2 A for the Jacobian blocks `J` of Model::stateJacobian.
    void factor(const BlockJacobian& J, double c1, double c2);
    /// Factors I − γJ (first-order form): S with c1 = γ, c2 = γ².
    void factorFirstOrder(const BlockJacobian& J, double gamma) { factor(J, gamma, gamma * gamma); }
    /// Solves (I − γJ) x = b in place (b: 12n, interleaved state order), after factorFirstOrder.
    void solveFirstOrder(double* b) const;
    /// Solves S x = r in place (r: 6n, q̈ order).
    void solveReduced(double* r) const;

private:
    using Block6 = Eigen::Matrix<double, 6, 6>;
    using Vec6 = Eigen::Matrix<double, 6, 1>;
    void solveBlocks(std::vector<Vec6>& x) const;

    double c1_ = 0.0;
    int n_ = 0;
    std::vector<Block6> aLower_, aDiag_, aUpper_;  // A = ∂q̈/∂q by blocks
    std::vector<Block6> sUpper_, eliminator_;       // S_{i,i+1} and S_{i,i−1} P_{i−1}⁻¹
    std::vector<Block6> pivotInverses_;             // P_i⁻¹, P_i = S_ii − eliminator_i S_{i−1,i}
    mutable std::vector<Vec6> work_;
};

}  // namespace rfem
