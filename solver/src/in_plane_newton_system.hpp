// NewtonSystem and ComplexNewtonSystem on a planar view's Jacobian (BlockJacobian::rfesPerBlock
// = 2): S = I − c1 D − c2 A is block tridiagonal in RFEs with 3×3 blocks (x, x3, φ in the
// plane), so the Thomas algorithm runs on 3×3 blocks per RFE instead of 6×6 blocks per pair of
// RFEs, whose off-diagonal blocks are three-quarters zero. The reduced vectors (6 per pair: the
// pair's two RFEs' 3 entries each) are the same memory, RFE k at 3k.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <vector>

#include "rfem/model.hpp"

namespace rfem {

class InPlaneNewtonSystem;
class InPlaneComplexNewtonSystem;
/// real.solveReduced(r) and complex.solveReduced(re, im) in the same passes over the RFEs (the
/// same operations: the two independent recurrences overlap in the processor), as the
/// collocation methods' Newton iterations need them.
void solveReducedTogether(const InPlaneNewtonSystem& real, double* r, const InPlaneComplexNewtonSystem& complex,
                          double* re, double* im);

class InPlaneNewtonSystem {
public:
    using Block3 = Eigen::Matrix3d;
    using Vec3 = Eigen::Vector3d;

    void factor(const BlockJacobian& J, double c1, double c2);
    /// (I − γJ) x = b in place (b: 12 per pair, [q_a, q_b, q̇_a, q̇_b]), γ = c1.
    void solveFirstOrder(double* b) const;
    /// S x = r in place (r: 3 per RFE).
    void solveReduced(double* r) const;

private:
    friend void solveReducedTogether(const InPlaneNewtonSystem&, double*, const InPlaneComplexNewtonSystem&, double*,
                                     double*);
    void solveBlocks(double* x) const;  // S x = r in place, 3 per RFE

    double gamma_ = 0.0;
    int n_ = 0;  // RFEs, the phantom of an odd count included
    std::vector<Block3> aLower_, aDiag_, aUpper_;
    std::vector<Block3> sUpper_, eliminator_, pivotInverses_;
    mutable std::vector<Vec3> work_;
};

/// The complex one: each complex 3×3 block M = Mr + i Mi is held as the real 6×6
/// [[Mr, −Mi], [Mi, Mr]] acting on [Re x; Im x], one vectorised product instead of four.
class InPlaneComplexNewtonSystem {
public:
    using Block6 = Eigen::Matrix<double, 6, 6>;
    using Vec6 = Eigen::Matrix<double, 6, 1>;

    void factor(const BlockJacobian& J, std::complex<double> c1, std::complex<double> c2);
    /// (I − γJ)(x + iy) = b + ic in place, γ = c1: `re` holds b, then x; `im` c, then y.
    void solveFirstOrder(double* re, double* im) const;
    /// S(x + iy) = b + ic in place (3 per RFE each).
    void solveReduced(double* re, double* im) const;

private:
    friend void solveReducedTogether(const InPlaneNewtonSystem&, double*, const InPlaneComplexNewtonSystem&, double*,
                                     double*);
    void solveBlocks() const;

    std::complex<double> gamma_ = 0.0;
    int n_ = 0;
    std::vector<Eigen::Matrix3d> aLower_, aDiag_, aUpper_;
    std::vector<Block6> sUpper_, eliminator_, pivotInverses_;
    mutable std::vector<Vec6> work_;
};

}  // namespace rfem
