// A0(t) and its exact derivatives from a Denavit–Hartenberg chain (MODEL.md §3).
#include <cmath>

#include "rfem/base_motion.hpp"

namespace rfem {

DhTransform dhTransform(const DhJoint& joint, double q) {
    const double th = joint.type == DhJoint::Type::Rotary ? joint.theta + q : joint.theta;
    const double d = joint.type == DhJoint::Type::Sliding ? joint.d + q : joint.d;
    const double ct = std::cos(th), st = std::sin(th);
    const double ca = std::cos(joint.alpha), sa = std::sin(joint.alpha);
    DhTransform out;
    out.T << ct, -st, 0, joint.a,
             st * ca, ct * ca, -sa, -sa * d,
             st * sa, ct * sa, ca, ca * d,
             0, 0, 0, 1;
    out.dT.setZero();
    out.ddT.setZero();
    if (joint.type == DhJoint::Type::Rotary) {
        // ∂/∂θ of the rotation columns 1, 2
        out.dT << -st, -ct, 0, 0,
                  ct * ca, -st * ca, 0, 0,
                  ct * sa, -st * sa, 0, 0,
                  0, 0, 0, 0;
        out.ddT << -ct, st, 0, 0,
                   -st * ca, -ct * ca, 0, 0,
                   -st * sa, -ct * sa, 0, 0,
                   0, 0, 0, 0;
    } else {
        out.dT(1, 3) = -sa;
        out.dT(2, 3) = ca;
    }
    return out;
}

namespace {

// Product T1·T2⋯Tj·ʲ_rT with its first and second time derivatives, built left to right:
// P' = P T, Ṗ' = Ṗ T + P Ṫ, P̈' = P̈ T + 2 Ṗ Ṫ + P T̈.
template <class Visit>
BasePose chainProduct(const BaseChain& chain, double t, Visit&& visitFrame) {
    BasePose p;
    for (const DhJoint& joint : chain.joints) {
        const JointValue psi = evaluateProfile(joint.profile, t);
        const DhTransform dh = dhTransform(joint, psi.value);
        if (psi.velocity == 0.0 && psi.acceleration == 0.0) {
            // a joint at rest only transforms: skip the products with zero derivatives
            p.A0 = p.A0 * dh.T;
            p.A0dot = p.A0dot * dh.T;
            p.A0ddot = p.A0ddot * dh.T;
        } else {
            const Eigen::Matrix4d Tdot = dh.dT * psi.velocity;
            const Eigen::Matrix4d Tddot = dh.ddT * (psi.velocity * psi.velocity) + dh.dT * psi.acceleration;
            const Eigen::Matrix4d A = p.A0 * dh.T;
            const Eigen::Matrix4d Ad = p.A0dot * dh.T + p.A0 * Tdot;
            const Eigen::Matrix4d Add = p.A0ddot * dh.T + 2.0 * p.A0dot * Tdot + p.A0 * Tddot;
            p.A0 = A;
            p.A0dot = Ad;
            p.A0ddot = Add;
        }
        visitFrame(p.A0);
    }
    p.A0 = p.A0 * chain.lastToBase;
    p.A0dot = p.A0dot * chain.lastToBase;
    p.A0ddot = p.A0ddot * chain.lastToBase;
    visitFrame(p.A0);
    return p;
}

}  // namespace

BasePose evaluateBase(const BaseChain& chain, double t) {
    return chainProduct(chain, t, [](const Eigen::Matrix4d&) {});
}

std::vector<Eigen::Matrix4d> jointFrames(const BaseChain& chain, double t) {
    std::vector<Eigen::Matrix4d> frames;
    chainProduct(chain, t, [&](const Eigen::Matrix4d& f) { frames.push_back(f); });
    return frames;
}

}  // namespace rfem
