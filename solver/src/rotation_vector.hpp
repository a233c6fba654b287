// The rotation vector φ of a finite rotation R = exp([φ]×) and its kinematics, for the exact
// variant: the body angular velocity is ω = J(φ) φ̇ with J the right Jacobian of SO(3), so
// φ̈ = J⁻¹(ω̇ − J̇ φ̇). J is singular only at |φ| = 2π.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rfem {

/// [w]×, the cross-product matrix: [w]× v = w × v.
Eigen::Matrix3d crossMatrix(const Eigen::Vector3d& w);

/// w of the skew part of S, ½(S − Sᵀ) = [w]×: the inverse of crossMatrix on skew matrices.
inline Eigen::Vector3d vee(const Eigen::Matrix3d& S) {
    return 0.5 * Eigen::Vector3d(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1));
}

/// R = exp([φ]×) (Rodrigues).
Eigen::Matrix3d rotationOfVector(const Eigen::Vector3d& phi);

/// R − I for R = exp([φ]×), without the cancellation of forming R first: small rotations keep
/// their digits.
Eigen::Matrix3d turnOfVector(const Eigen::Vector3d& phi);

/// A rotation vector of R with |φ| ≤ π.
Eigen::Vector3d vectorOfRotation(const Eigen::Matrix3d& R);

/// The small-rotation series the maps share (below |φ| = 0.05, truncation below 1e-16), for one
/// double or for two in the lanes of an Eigen::Array2d (exact_spring_pair.cpp): the same terms
/// in the same order, so the same values either way.
/// |φ|/sin|φ| = asin(x)/x by its series in x2 = x² = sin²|φ| (vectorOfTurn's).
template <class T>
inline T asinOverSineSeries(const T& x2) {
    return T(1.0 + x2 * (1.0 / 6.0 + x2 * (3.0 / 40.0 + x2 * (5.0 / 112.0 + x2 * (35.0 / 1152.0 + x2 * (63.0 / 2816.0))))));
}
/// J(φ)⁻¹'s c = 1/θ² − cot(θ/2)/(2θ) by its series in t2 = θ² (RightJacobianInverseAction's).
template <class T>
inline T inverseCoefficientSeries(const T& t2) {
    return T(1.0 / 12.0 + t2 * (1.0 / 720.0 + t2 * (1.0 / 30240.0 + t2 * (1.0 / 1209600.0))));
}
/// Where the series apply: |φ|² (or sin²|φ|) below this.
constexpr double kSmallRotation2 = 0.05 * 0.05;

/// The rotation vector of R = I + T (|φ| ≤ π) from its turn T = R − I, with the digits of a
/// small rotation kept (from the skew part of T, not from R).
/// (Inline: an SDE's small relative rotation by the series, the rest by vectorOfLargerTurn.)
Eigen::Vector3d vectorOfLargerTurn(const Eigen::Matrix3d& T, const Eigen::Vector3d& skew, double sine2, double cosine);
inline Eigen::Vector3d vectorOfTurn(const Eigen::Matrix3d& T) {
    // skew part sin|φ| φ/|φ|, cos|φ| = 1 + tr T / 2
    const Eigen::Vector3d s = 0.5 * Eigen::Vector3d(T(2, 1) - T(1, 2), T(0, 2) - T(2, 0), T(1, 0) - T(0, 1));
    const double sine2 = s.squaredNorm(), cosine = 1.0 + 0.5 * T.trace();
    // a small rotation (sin|φ| < 0.05, cos|φ| > 0, as an SDE's): |φ|/sin|φ| = asin(x)/x by its
    // series in x = sin|φ| (truncation below 1e-17), without the atan2 (nor a square root)
    if (sine2 < kSmallRotation2 && cosine > 0.0) return asinOverSineSeries(sine2) * s;
    return vectorOfLargerTurn(T, s, sine2, cosine);
}

/// Right Jacobian J(φ) = I − a[φ]× + b[φ]×², a = (1 − cos|φ|)/|φ|², b = (|φ| − sin|φ|)/|φ|³:
/// body angular velocity ω = J φ̇ of R = exp([φ]×).
Eigen::Matrix3d rightJacobian(const Eigen::Vector3d& phi);

/// J(φ)⁻¹ (finite for |φ| < 2π).
Eigen::Matrix3d rightJacobianInverse(const Eigen::Vector3d& phi);

/// J(φ)⁻¹ applied to vectors without forming it: J⁻¹ v = v + φ × v / 2 + c (φ(φ·v) − |φ|² v), with
/// c of rightJacobianInverse, and J⁻ᵀ v the same with −φ × v / 2 ([φ]×² is symmetric). Within
/// rounding of rightJacobianInverse(φ) v (an SDE's E⁻¹ acts on two or three vectors per call).
class RightJacobianInverseAction {
public:
    // inline with the series of a small rotation (an SDE's relative one, as a rule): called once
    // per SDE and evaluation, its Horner chain then overlaps the caller's work (out of line, the
    // call took 3× its share of instructions in time at n = 60)
    explicit RightJacobianInverseAction(const Eigen::Vector3d& phi)
        : phi_(phi), t2_(phi.squaredNorm()), c_(coefficient(t2_)) {}
    /// J⁻¹'s c of |φ|² = t2 (the series below |φ| = 0.05)
    static double coefficient(double t2) {
        return t2 < kSmallRotation2 ? inverseCoefficientSeries(t2) : inverseCoefficientClosed(t2);
    }
    // inline: a call per SDE and evaluation, a few products each
    Eigen::Vector3d times(const Eigen::Vector3d& v) const { return v + 0.5 * phi_.cross(v) + c_ * (phi_.dot(v) * phi_ - t2_ * v); }
    Eigen::Vector3d transposeTimes(const Eigen::Vector3d& v) const {
        return v - 0.5 * phi_.cross(v) + c_ * (phi_.dot(v) * phi_ - t2_ * v);
    }

private:
    static double inverseCoefficientClosed(double t2);  // J⁻¹'s c by its closed form
    Eigen::Vector3d phi_;
    double t2_ = 0.0, c_ = 0.0;
};

/// J̇ φ̇ = d/dt[J(φ(t))] φ̇, the velocity-product term of ω̇ = J φ̈ + J̇ φ̇.
Eigen::Vector3d rightJacobianRate(const Eigen::Vector3d& phi, const Eigen::Vector3d& phidot);

/// What the exact variant's equations need of one rotation vector at once: the turn R − I,
/// J(φ), J(φ)⁻¹ and the coefficients of J̇, with the trigonometry of |φ| and |φ|/2 evaluated once
/// (the separate functions above, called one by one, repeat it). Bit for bit their values.
struct RotationVectorMaps {
    Eigen::Matrix3d turn, J, Jinv;
    double a = 0.0, b = 0.0, aPrimeOverTheta = 0.0, bPrimeOverTheta = 0.0;  ///< J's coefficients and a′/|φ|, b′/|φ|.
};
RotationVectorMaps rotationVectorMaps(const Eigen::Vector3d& phi);
/// J̇ φ̇ from the maps of φ (rightJacobianRate without its own trigonometry).
Eigen::Vector3d rightJacobianRate(const RotationVectorMaps& maps, const Eigen::Vector3d& phi, const Eigen::Vector3d& phidot);

/// What the exact variant's right-hand side needs of φ: the turn R − I and the coefficients of
/// J = I − aS + bS², J⁻¹ = I + S/2 + cS² (S = [φ]×) and J̇, without the 3 × 3 matrices J, J⁻¹: it
/// applies them to one vector each (rotationVectorMaps' products within rounding).
struct RotationVectorTurn {
    Eigen::Matrix3d turn;
    Eigen::Vector3d phi;
    double a = 0.0, b = 0.0, c = 0.0, aPrimeOverTheta = 0.0, bPrimeOverTheta = 0.0;
    /// J(φ) v and J(φ)⁻¹ v.
    Eigen::Vector3d jacobianTimes(const Eigen::Vector3d& v) const { return jacobianTimes(phi, v); }
    /// The same with the caller's φ, equal to `phi`: read right after rotationVectorTurn wrote
    /// it, the member's packets span two scalar stores, which stalls their loads.
    Eigen::Vector3d jacobianTimes(const Eigen::Vector3d& phiCopy, const Eigen::Vector3d& v) const {
        const Eigen::Vector3d pv = phiCopy.cross(v);
        return v - a * pv + b * phiCopy.cross(pv);
    }
    /// w = J(φ) φ̇ and J̇ φ̇ from the turn's coefficients at once (the right-hand side's, once per
    /// RFE and evaluation): they share φ × φ̇ and φ × (φ × φ̇). phiCopy as in jacobianTimes; w is
    /// jacobianTimes(φ̇)'s value.
    void rates(const Eigen::Vector3d& phiCopy, const Eigen::Vector3d& phidot, Eigen::Vector3d& w,
               Eigen::Vector3d& jacobianRate) const {
        const Eigen::Vector3d pv = phiCopy.cross(phidot), ppv = phiCopy.cross(pv);
        w = phidot - a * pv + b * ppv;
        const double p = phiCopy.dot(phidot);
        jacobianRate = -aPrimeOverTheta * p * pv + bPrimeOverTheta * p * ppv + b * phidot.cross(pv);
    }
    Eigen::Vector3d jacobianInverseTimes(const Eigen::Vector3d& v) const {
        const Eigen::Vector3d pv = phi.cross(v);
        return v + 0.5 * pv + c * phi.cross(pv);
    }
};
RotationVectorTurn rotationVectorTurn(const Eigen::Vector3d& phi);
/// The same into m (the right-hand side's per-RFE store: no copy of a returned one).
void rotationVectorTurn(const Eigen::Vector3d& phi, RotationVectorTurn& m);

/// The body-fixed X-Y-Z Euler angles θ of R = Rx(θ1) Ry(θ2) Rz(θ3), θ1, θ3 ∈ (−π, π],
/// θ2 ∈ [−π/2, π/2].
Eigen::Vector3d eulerXyzAngles(const Eigen::Matrix3d& R);

/// E⁻¹(θ): θ̇ = E⁻¹ ω for the body angular velocity ω of Rx(θ1) Ry(θ2) Rz(θ3); singular at
/// cos θ2 = 0 (gimbal lock).
Eigen::Matrix3d eulerXyzRateMatrix(const Eigen::Vector3d& theta);

}  // namespace rfem
