// The Newton matrices of implicit methods, solved with the structure of the equations. With
// J = [[0, I], [A, D]] per RFE (A = ∂q̈/∂q, D = ∂q̈/∂q̇, both block tridiagonal), every implicit
// method here needs S = I − c1 D − c2 A (6n, block tridiagonal), solved by block LU (the
// Thomas algorithm on 6×6 blocks): O(n) with small constants, unlike a 12n band LU.
// - BDF and DIRK stages: I − γJ reduces to S with c1 = γ, c2 = γ² (solveFirstOrder);
// - Newmark/HHT: ∂(residual)/∂q̈ is M·S with c1 = (1+α)γ_N h, c2 = (1+α)β h² (solveReduced);
// - three-stage collocation (gauss6, radau5): the stage system splits into I − γJ for one real
//   γ and one complex γ (ComplexNewtonSystem).
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <vector>

#include "in_plane_newton_system.hpp"
#include "rfem/model.hpp"
#include "split_complex_block_lu.hpp"

namespace rfem {

class NewtonSystem;
class ComplexNewtonSystem;
/// real.solveReduced(r) and complex.solveReduced(re, im); on a planar view's Jacobians in the
/// same passes over the RFEs (in_plane_newton_system.hpp), as the collocation methods need them.
void solveReducedTogether(const NewtonSystem& real, double* r, const ComplexNewtonSystem& complex, double* re,
                          double* im);

class NewtonSystem {
public:
    using Block6 = Eigen::Matrix<double, 6, 6>;
    using Vec6 = Eigen::Matrix<double, 6, 1>;

    /// Factors S = I − c1 D − c2 A for the Jacobian blocks `J` of Model::stateJacobian.
    void factor(const BlockJacobian& J, double c1, double c2);
    /// Factors I − γJ (first-order form): S with c1 = γ, c2 = γ², and keeps A for solveFirstOrder
    /// (factor alone does not: the reduced solves, all the collocation methods use, need only S).
    void factorFirstOrder(const BlockJacobian& J, double gamma);
    /// Solves (I − γJ) x = b in place (b: 12n, interleaved state order), after factorFirstOrder.
    void solveFirstOrder(double* b) const;
    /// Solves S x = r in place (r: 6n, q̈ order).
    void solveReduced(double* r) const;

private:
    friend void solveReducedTogether(const NewtonSystem&, double*, const ComplexNewtonSystem&, double*, double*);
    void solveBlocks(std::vector<Vec6>& x) const;

    double c1_ = 0.0;
    int n_ = 0;
    std::vector<Block6> aLower_, aDiag_, aUpper_;  // A = ∂q̈/∂q by blocks
    std::vector<Block6> sUpper_, eliminator_;       // S_{i,i+1} and S_{i,i−1} P_{i−1}⁻¹
    std::vector<Block6> pivotInverses_;             // P_i⁻¹, P_i = S_ii − eliminator_i S_{i−1,i}
    mutable std::vector<Vec6> work_;
    bool inPlane_ = false;  // a planar view's Jacobian: solved on 3×3 blocks per RFE
    InPlaneNewtonSystem inPlaneSystem_;
};

/// S or I − γJ for complex c1, c2 or γ, solved on real and imaginary parts held apart (the
/// blocks of the LU as pairs of real matrices), so that every product is a real, vectorised one.
class ComplexNewtonSystem {
public:
    using Block6 = NewtonSystem::Block6;
    using Vec6 = NewtonSystem::Vec6;

    /// Factors S = I − c1 D − c2 A.
    void factor(const BlockJacobian& J, std::complex<double> c1, std::complex<double> c2);
    /// As NewtonSystem::factorFirstOrder.
    void factorFirstOrder(const BlockJacobian& J, std::complex<double> gamma);
    /// Solves (I − γJ)(x + iy) = b + ic in place: `re` holds b, then x; `im` holds c, then y
    /// (12n each, interleaved state order), after factorFirstOrder.
    void solveFirstOrder(double* re, double* im) const;
    /// Solves S(x + iy) = b + ic in place (6n each, q̈ order).
    void solveReduced(double* re, double* im) const;

private:
    friend void solveReducedTogether(const NewtonSystem&, double*, const ComplexNewtonSystem&, double*, double*);
    using Split = SplitComplexBlock;
    void solveBlocks(std::vector<Vec6>& xr, std::vector<Vec6>& xi) const;

    std::complex<double> gamma_ = 0.0;
    int n_ = 0;
    std::vector<Block6> aLower_, aDiag_, aUpper_;
    std::vector<Split> sUpper_, eliminator_, pivotInverses_;
    mutable std::vector<Vec6> workRe_, workIm_;
    bool inPlane_ = false;
    InPlaneComplexNewtonSystem inPlaneSystem_;
};

}  // namespace rfem
