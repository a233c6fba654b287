// Unit quaternions of the exact variant's rotation vectors: what the output samples' energies
// need of an element's rotation (R applied to a vector, the relative rotation of two elements
// and its rotation vector) from one sincos of |φ|/2, without forming 3 × 3 matrices.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rfem {

/// q = (w, v) = (cos(|φ|/2), sin(|φ|/2) φ/|φ|) of rotation vector φ [rad]; R(q) = exp([φ]×).
struct UnitQuaternion {
    double w = 1.0;
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
};

/// q of φ and the body angular velocity ω = J(φ)φ̇ [rad/s] (turnAndRate's ω, within rounding).
struct QuaternionAndRate {
    UnitQuaternion q;
    Eigen::Vector3d omega;
};
QuaternionAndRate quaternionAndRate(const Eigen::Vector3d& phi, const Eigen::Vector3d& phidot);

/// R(l)ᵀ R(p) as a quaternion: conj(l) ⊗ p.
inline UnitQuaternion relativeQuaternion(const UnitQuaternion& l, const UnitQuaternion& p) {
    return {l.w * p.w + l.v.dot(p.v), l.w * p.v - p.w * l.v - l.v.cross(p.v)};
}

/// (R − I) x of R = R(q), without the identity (small rotations keep their digits).
inline Eigen::Vector3d turnTimes(const UnitQuaternion& q, const Eigen::Vector3d& x) {
    // R x = x + 2w (v × x) + 2 v × (v × x)
    const Eigen::Vector3d c = q.v.cross(x);
    return 2.0 * (q.w * c + q.v.cross(c));
}

/// Rᵀ x of R = R(q).
inline Eigen::Vector3d rotateBack(const UnitQuaternion& q, const Eigen::Vector3d& x) {
    // Rᵀ = R(conj q)
    const Eigen::Vector3d c = q.v.cross(x);
    return x + 2.0 * (q.v.cross(c) - q.w * c);
}

/// The rotation vector θ of q, |θ| ≤ π (q and −q are the same rotation); below |θ| ≈ 0.1 by the
/// series of asin(x)/x in x = |v| (no atan2), keeping a small relative rotation's digits.
Eigen::Vector3d vectorOfQuaternion(const UnitQuaternion& q);

}  // namespace rfem
