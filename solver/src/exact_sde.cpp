// The gradient of the SDE energy by the chain rule through θ(Q) and d:
//   body variations δ_l, δ_p: δQ_body = δ_p − Qᵀδ_l, δθ = E⁻¹ δQ_body (E the right Jacobian
//   J(θ) of SO(3) for the rotation vector, the Euler-rate matrix for the X-Y-Z angles),
//   δd = R_lᵀ(δx_p − δx_l) − Q[η_p]× δ_p + [d + η_l]× δ_l.
// The rates θ̇, ḋ follow from the same map with (δx, δ) → (v, w).
#include "exact_sde.hpp"

#include "rotation_vector.hpp"

namespace rfem {
namespace {

struct Kinematics {
    Eigen::Matrix3d Q;     // R_lᵀ R_p
    Eigen::Vector3d theta, d, etaL, etaP;
};

Kinematics kinematics(const SpringDampingElement& sde, const ElementPose& l, const ElementPose& p, SdeRotation measure) {
    Kinematics k;
    k.etaL = vec(sde.etaL);
    k.etaP = vec(sde.etaP);
    // R_l = I exactly (the clamp's, RFE 0): the products with it are copies, skipped
    const bool lUnturned = l.turn.isZero(0.0);
    if (measure == SdeRotation::RotationVector && lUnturned) {
        k.theta = vectorOfTurn(p.turn);
        k.Q = p.R;
        k.d = p.u - l.u + p.turn * k.etaP;
        return k;
    }
    if (measure == SdeRotation::EulerXyz) {
        k.Q = l.R.transpose() * p.R;
        k.theta = eulerXyzAngles(k.Q);
    } else {
        // Q − I from the turns, so that small relative rotations keep their digits; Q from it
        // (one 3 × 3 product, not two). Entry by entry in scalars, in the order of Eigen's
        // product: its packets were filled through the stack, a stall on each load
        Eigen::Matrix3d turn;
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i)
                turn(i, j) = l.turn(0, i) * p.R(0, j) + l.turn(1, i) * p.R(1, j) + l.turn(2, i) * p.R(2, j) + p.turn(i, j);
        k.theta = vectorOfTurn(turn);
        k.Q = turn + Eigen::Matrix3d::Identity();
    }
    // o_M − o_F = (u_p − u_l) + (R_p − I)η_p − (R_l − I)η_l: the undeformed places of both
    // points are the SDE point, so they cancel exactly
    k.d = l.R.transpose() * (p.u - l.u + p.turn * k.etaP - l.turn * k.etaL);
    return k;
}

}  // namespace

ElementPose elementPose(const Eigen::Matrix3d& R, const Eigen::Vector3d& u) {
    return {R, R - Eigen::Matrix3d::Identity(), u};
}

ExactSdeDeformation exactSdeDeformation(const SpringDampingElement& sde, const ElementPose& l, const ElementPose& p,
                                        SdeRotation measure) {
    const Kinematics k = kinematics(sde, l, p, measure);
    return {k.theta, k.d};
}

double exactSdeEnergy(const SpringDampingElement& sde, const ElementPose& l, const ElementPose& p, SdeRotation measure) {
    return exactSdeEnergy(sde, exactSdeDeformation(sde, l, p, measure));
}

ExactSdeWrenches exactSdeWrenches(const SpringDampingElement& sde, const ElementPose& l, const ElementPose& p,
                                  const ElementVelocity& vl, const ElementVelocity& vp, bool withDampers,
                                  SdeRotation measure) {
    const Kinematics k = kinematics(sde, l, p, measure);
    // E⁻¹ as a matrix for the Euler angles; for the rotation vector J⁻¹ by its action (no 3 × 3)
    const bool euler = measure == SdeRotation::EulerXyz;
    const Eigen::Matrix3d eulerInverse = euler ? eulerXyzRateMatrix(k.theta) : Eigen::Matrix3d(Eigen::Matrix3d::Zero());
    const RightJacobianInverseAction jacobianInverse(euler ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : k.theta);
    auto Einv = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d {
        return euler ? Eigen::Vector3d(eulerInverse * v) : jacobianInverse.times(v);
    };
    auto EinvT = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d {
        return euler ? Eigen::Vector3d(eulerInverse.transpose() * v) : jacobianInverse.transposeTimes(v);
    };
    // the stresses conjugate to θ and d
    Eigen::Vector3d rotational = vec(sde.k).cwiseProduct(k.theta);
    Eigen::Vector3d translational = vec(sde.c).cwiseProduct(k.d);
    if (withDampers) {
        const Eigen::Vector3d thetaRate = Einv(vp.w - k.Q.transpose() * vl.w);
        const Eigen::Vector3d dRate =
            l.R.transpose() * (vp.v - vl.v) + k.Q * vp.w.cross(k.etaP) + (k.d + k.etaL).cross(vl.w);
        rotational += vec(sde.dk).cwiseProduct(thetaRate);
        translational += vec(sde.dc).cwiseProduct(dRate);
    }
    // ∂V/∂δ_p of the rotational part is E⁻ᵀ(kθ); of δ_l, −Q E⁻ᵀ(kθ)
    const Eigen::Vector3d tauQ = EinvT(rotational);
    const Eigen::Vector3d force = l.R * translational;  // ∂V/∂x_p
    ExactSdeWrenches w;
    w.onP.force = -force;
    w.onL.force = force;
    w.onP.torque = -(tauQ + k.etaP.cross(k.Q.transpose() * translational));
    w.onL.torque = k.Q * tauQ + (k.d + k.etaL).cross(translational);
    return w;
}

}  // namespace rfem
