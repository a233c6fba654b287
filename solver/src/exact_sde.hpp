// One spring-damping element of the exact variant: a 6-DOF spring between frame F, fixed on
// RFE l at the SDE point with l's axes, and frame M, fixed on RFE p at the same point.
// Deformation: θ, a measure of the rotation Q = R_lᵀR_p of M relative to F, and
// d = R_lᵀ(o_M − o_F). Energy ½ Σ k_j θ_j² + ½ Σ c_j d_j²; the dampers act on θ̇ and ḋ. Forces
// are the exact gradient: nothing is truncated. The measures of θ (SdeRotation):
// - rotation-vector: θ = log Q, Q = exp([θ]×). Swapping l and p turns θ into −θ exactly, and
//   θ has the same components in F, M and the midpoint frame (Qθ = θ), so the spring has no
//   preferred end; for the relative rotation of a smoothly bent piece θ = Δκ + O(Δ³);
// - euler-xyz: the body-fixed X-Y-Z Euler angles, Q = Rx(θ1)Ry(θ2)Rz(θ3) (θ2 within ±π/2),
//   as Simbody's bushing: θ3 = ψ3 + ½ψ1ψ2 + … of the rotation vector ψ, a quadratic term of
//   bending and twist that is O(Δ²) per SDE and leaves the chain of n an O(1/n) error.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rfem/link.hpp"
#include "rfem/model.hpp"
#include "rotation_vector.hpp"
#include "unit_quaternion.hpp"

namespace rfem {

/// An SDE's triple (η_l, η_p, c, k, dc, dk of SpringDampingElement) as a vector, in its units.
inline Eigen::Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

/// Pose of an RFE relative to {r}: rotation R [-], the same less the identity (kept apart so
/// that small rotations keep their digits in the SDE deformation), and u, the displacement of
/// the mass centre from its undeformed place (0, 0, x3c) in {r} axes [m].
struct ElementPose {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d turn = Eigen::Matrix3d::Zero();  ///< R − I.
    Eigen::Vector3d u = Eigen::Vector3d::Zero();
};
/// The pose of rotation R and centre displacement u (turn = R − I as computed).
ElementPose elementPose(const Eigen::Matrix3d& R, const Eigen::Vector3d& u);

/// Velocity of an RFE relative to {r}: v = ẋ in {r} axes [m/s]; w, the angular velocity
/// relative to {r} in the RFE's own axes (Ṙ = R[w]×) [rad/s].
struct ElementVelocity {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
};

/// θ [rad] and d [m] of one SDE (or of two, in lanes: unit_quaternion.hpp).
template <class T>
struct ExactSdeDeformationOf {
    Vec3Of<T> theta = Vec3Of<T>::Zero();
    Vec3Of<T> d = Vec3Of<T>::Zero();
};
using ExactSdeDeformation = ExactSdeDeformationOf<double>;
ExactSdeDeformation exactSdeDeformation(const SpringDampingElement& sde, const ElementPose& l, const ElementPose& p,
                                        SdeRotation measure);

/// An SDE's arms η_l, η_p and stiffnesses k, c as vectors: of one SDE, or of two in lanes.
template <class T>
struct SdeConstantsOf {
    Vec3Of<T> etaL, etaP, k, c;
};
inline SdeConstantsOf<double> sdeConstants(const SpringDampingElement& s) {
    return {vec(s.etaL), vec(s.etaP), vec(s.k), vec(s.c)};
}
inline SdeConstantsOf<Eigen::Array2d> sdeConstants(const SpringDampingElement& a, const SpringDampingElement& b) {
    auto lanes = [](const std::array<double, 3>& x, const std::array<double, 3>& y) {
        Lanes3 out;
        out << x[0], x[1], x[2], y[0], y[1], y[2];
        return out;
    };
    return {lanes(a.etaL, b.etaL), lanes(a.etaP, b.etaP), lanes(a.k, b.k), lanes(a.c, b.c)};
}

/// θ of relative rotation Q by the measure (the Euler angles lane by lane, from Q's matrix).
inline Eigen::Vector3d sdeRotationOf(const UnitQuaternion& Q, SdeRotation measure) {
    return measure == SdeRotation::EulerXyz ? eulerXyzAngles(rotationOf(Q)) : vectorOfQuaternion(Q);
}
inline Lanes3 sdeRotationOf(const UnitQuaternionLanes& Q, SdeRotation measure) {
    if (measure != SdeRotation::EulerXyz) return vectorOfQuaternion(Q);
    Lanes3 theta;
    for (int j = 0; j < 2; ++j) theta.row(j) = sdeRotationOf(lane(Q, j), measure).transpose();
    return theta;
}

/// θ and d of one SDE (or two) from its RFEs' rotations as unit quaternions and their centre
/// displacements u_l, u_p: exactSdeDeformation within rounding, for the output samples'
/// energies (no 3 × 3 matrix but the Euler angles' Q). Inline: once per SDE and sample.
template <class T>
inline ExactSdeDeformationOf<T> exactSdeDeformation(const SdeConstantsOf<T>& sde, const UnitQuaternionOf<T>& l,
                                             const Vec3Of<T>& ul, const UnitQuaternionOf<T>& p, const Vec3Of<T>& up,
                                             SdeRotation measure) {
    const UnitQuaternionOf<T> Q = relativeQuaternion(l, p);
    const Vec3Of<T> du = up - ul;
    ExactSdeDeformationOf<T> k;
    k.theta = sdeRotationOf(Q, measure);
    // d = R_lᵀ(Δu + (R_p − I)η_p − (R_l − I)η_l) = Δu + (R_lᵀ − I)(Δu + η_l − η_p) + (Q − I)η_p
    // (R_lᵀR_p = Q): two rotations of a vector, not three; all three terms small with the turns
    k.d = du + turnBackTimes(l, du + sde.etaL - sde.etaP) + turnTimes(Q, sde.etaP);
    return k;
}

/// Strain energy ½ Σ k_j θ_j² + ½ Σ c_j d_j² [J] of deformation `def` (of one SDE or two).
template <class T>
inline T exactSdeEnergy(const SdeConstantsOf<T>& sde, const ExactSdeDeformationOf<T>& def) {
    T e = filled<T>(0.0);
    for (int j = 0; j < 3; ++j) {
        const T theta = component(def.theta, j), d = component(def.d, j);
        e += 0.5 * (component(sde.k, j) * theta * theta + component(sde.c, j) * d * d);
    }
    return e;
}
inline double exactSdeEnergy(const SpringDampingElement& sde, const ExactSdeDeformation& def) {
    return exactSdeEnergy(sdeConstants(sde), def);
}

/// The same of the SDE between poses l and p.
double exactSdeEnergy(const SpringDampingElement& sde, const ElementPose& l, const ElementPose& p, SdeRotation measure);

/// What an SDE exerts on one RFE: force in {r} axes [N], torque in the RFE's own axes [N m]
/// (the work conjugate of a body-fixed rotation increment R → R exp([δ]×)).
struct Wrench {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};
struct ExactSdeWrenches {
    Wrench onL, onP;
};

/// The spring forces −∂V/∂(pose) and, with `withDampers`, the damper forces for the rates θ̇, ḋ
/// of the given velocities (the same gradient applied to the damper stresses).
ExactSdeWrenches exactSdeWrenches(const SpringDampingElement& sde, const ElementPose& l, const ElementPose& p,
                                  const ElementVelocity& vl, const ElementVelocity& vp, bool withDampers,
                                  SdeRotation measure);

}  // namespace rfem
