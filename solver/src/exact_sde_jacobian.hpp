// The exact derivative of one SDE's wrenches (exact_sde.hpp) with respect to the state
// coordinates of its two RFEs: the tangent Bᵀ diag(c, k) B of exact_spring_tangent.hpp plus
// what it leaves out, the stresses times the change of Bᵀ with the poses (geometric
// stiffness), the change of the damper rates θ̇, ḋ with the poses, and the change of the body
// angular velocity w = J(φ) φ̇ with φ.
#pragma once

#include <Eigen/Core>

#include "exact_sde.hpp"
#include "rotation_vector.hpp"

namespace rfem {

/// One RFE end of an SDE as the state has it: pose, velocity, the maps of its φ and φ̇.
struct ExactSdeEnd {
    const ElementPose* pose = nullptr;
    ElementVelocity velocity;
    const RotationVectorMaps* maps = nullptr;  ///< Null for the clamped RFE 0 (J = I, no φ).
    Eigen::Vector3d phi = Eigen::Vector3d::Zero(), phidot = Eigen::Vector3d::Zero();
};

/// Rows (force on l [N], torque on l in l's axes [N m], force on p, torque on p); columns the
/// state coordinates (u_l, φ_l, u̇_l, φ̇_l, u_p, φ_p, u̇_p, φ̇_p).
Eigen::Matrix<double, 12, 24> exactSdeWrenchJacobian(const SpringDampingElement& sde, const ExactSdeEnd& l,
                                                     const ExactSdeEnd& p, bool withDampers, SdeRotation measure);

/// ∂(J(φ)v)/∂φ (transposed: ∂(J(φ)ᵀv)/∂φ) from the maps of φ [1/rad × units of v].
Eigen::Matrix3d rightJacobianProductDerivative(const RotationVectorMaps& maps, const Eigen::Vector3d& phi,
                                               const Eigen::Vector3d& v, bool transposed);

}  // namespace rfem
