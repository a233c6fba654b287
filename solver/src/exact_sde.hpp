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

/// θ [rad] and d [m] of one SDE.
struct ExactSdeDeformation {
    Eigen::Vector3d theta = Eigen::Vector3d::Zero();
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
};
ExactSdeDeformation exactSdeDeformation(const SpringDampingElement& sde, const ElementPose& l, const ElementPose& p,
                                        SdeRotation measure);

/// θ and d of one SDE from its RFEs' rotations as unit quaternions and their centre
/// displacements u_l, u_p: exactSdeDeformation within rounding, for the output samples'
/// energies (no 3 × 3 matrix but the Euler angles' Q). Inline: once per SDE and sample.
inline ExactSdeDeformation exactSdeDeformation(const SpringDampingElement& sde, const UnitQuaternion& l,
                                               const Eigen::Vector3d& ul, const UnitQuaternion& p,
                                               const Eigen::Vector3d& up, SdeRotation measure) {
    const UnitQuaternion Q = relativeQuaternion(l, p);
    const Eigen::Vector3d etaP = vec(sde.etaP), du = up - ul;
    ExactSdeDeformation k;
    k.theta = measure == SdeRotation::EulerXyz ? eulerXyzAngles(rotationOf(Q)) : vectorOfQuaternion(Q);
    // d = R_lᵀ(Δu + (R_p − I)η_p − (R_l − I)η_l) = Δu + (R_lᵀ − I)(Δu + η_l − η_p) + (Q − I)η_p
    // (R_lᵀR_p = Q): two rotations of a vector, not three; all three terms small with the turns
    k.d = du + turnBackTimes(l, du + vec(sde.etaL) - etaP) + turnTimes(Q, etaP);
    return k;
}

/// Strain energy ½ Σ k_j θ_j² + ½ Σ c_j d_j² [J] of deformation `def`.
inline double exactSdeEnergy(const SpringDampingElement& sde, const ExactSdeDeformation& def) {
    double e = 0.0;
    for (int j = 0; j < 3; ++j) e += 0.5 * (sde.k[j] * def.theta[j] * def.theta[j] + sde.c[j] * def.d[j] * def.d[j]);
    return e;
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
