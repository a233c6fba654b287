// A0(t) and its exact derivatives from a Denavit–Hartenberg chain (docs/model.md §3).
#include <cmath>

#include "rfem/base_motion.hpp"

namespace rfem {

namespace {

DhTransform dhTransform(const DhJoint& joint, double q, double ca, double sa) {
    const double th = joint.type == DhJoint::Type::Rotary ? joint.theta + q : joint.theta;
    const double d = joint.type == DhJoint::Type::Sliding ? joint.d + q : joint.d;
    const double ct = std::cos(th), st = std::sin(th);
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

// Craig's DH matrix alone, for joints at rest.
Eigen::Matrix4d dhMatrix(const DhJoint& joint, double q, double ca, double sa) {
    const double th = joint.type == DhJoint::Type::Rotary ? joint.theta + q : joint.theta;
    const double d = joint.type == DhJoint::Type::Sliding ? joint.d + q : joint.d;
    const double ct = std::cos(th), st = std::sin(th);
    Eigen::Matrix4d T;
    T << ct, -st, 0, joint.a,
         st * ca, ct * ca, -sa, -sa * d,
         st * sa, ct * sa, ca, ca * d,
         0, 0, 0, 1;
    return T;
}

// X·Y for 4×4 matrices whose bottom row is [0 0 0 1] (rigid: a pose) or zero (a time
// derivative of one): only the top three rows are computed, from the top-left 3×3 of X.
Eigen::Matrix4d product(const Eigen::Matrix4d& X, bool xRigid, const Eigen::Matrix4d& Y, bool yRigid) {
    Eigen::Matrix4d P;
    P.topRows<3>().noalias() = X.topLeftCorner<3, 3>() * Y.topRows<3>();
    if (yRigid) P.topRightCorner<3, 1>() += X.topRightCorner<3, 1>();
    P.row(3).setZero();
    if (xRigid && yRigid) P(3, 3) = 1.0;
    return P;
}

// One factor more of the product T1·T2⋯Tj·ʲ_rT with its first and second time derivatives,
// built left to right: P' = P T, Ṗ' = Ṗ T + P Ṫ, P̈' = P̈ T + 2 Ṗ Ṫ + P T̈. Every right-hand
// side evaluates it, so products known to be zero are skipped (`first`: P = I so far;
// `moving` false: Ṗ = P̈ = 0 so far; a joint at rest has Ṫ = T̈ = 0) and the rest use the rigid
// structure (product above).
void appendJoint(BasePose& p, bool first, bool& moving, const DhJoint& joint, double ca, double sa, double t) {
    const JointValue psi = evaluateProfile(joint.profile, t);
    if (psi.velocity == 0.0 && psi.acceleration == 0.0) {  // at rest now
        const Eigen::Matrix4d T = dhMatrix(joint, psi.value, ca, sa);
        if (moving) {
            p.A0dot = product(p.A0dot, false, T, true);
            p.A0ddot = product(p.A0ddot, false, T, true);
        }
        p.A0 = first ? T : product(p.A0, true, T, true);
        return;
    }
    const DhTransform dh = dhTransform(joint, psi.value, ca, sa);
    const Eigen::Matrix4d Tdot = dh.dT * psi.velocity;
    const Eigen::Matrix4d Tddot = dh.ddT * (psi.velocity * psi.velocity) + dh.dT * psi.acceleration;
    if (moving) {
        p.A0ddot = product(p.A0ddot, false, dh.T, true) + 2.0 * product(p.A0dot, false, Tdot, false) +
                   product(p.A0, true, Tddot, false);
        p.A0dot = product(p.A0dot, false, dh.T, true) + product(p.A0, true, Tdot, false);
    } else {
        p.A0ddot = first ? Tddot : product(p.A0, true, Tddot, false);
        p.A0dot = first ? Tdot : product(p.A0, true, Tdot, false);
    }
    p.A0 = first ? dh.T : product(p.A0, true, dh.T, true);
    moving = true;
}

// The product times a constant pose C: P' = P C, Ṗ' = Ṗ C, P̈' = P̈ C.
void appendConstant(BasePose& p, bool moving, const Eigen::Matrix4d& C) {
    p.A0 = product(p.A0, true, C, true);
    if (moving) {
        p.A0dot = product(p.A0dot, false, C, true);
        p.A0ddot = product(p.A0ddot, false, C, true);
    }
}

// The whole product T1·T2⋯Tj·ʲ_rT, each frame ⁰_iT and then ⁰_rT passed to visitFrame.
template <class Visit>
BasePose chainProduct(const BaseChain& chain, double t, Visit&& visitFrame) {
    BasePose p;
    bool first = true, moving = false;
    for (const DhJoint& joint : chain.joints) {
        appendJoint(p, first, moving, joint, std::cos(joint.alpha), std::sin(joint.alpha), t);
        first = false;
        visitFrame(p.A0);
    }
    appendConstant(p, moving, chain.lastToBase);
    visitFrame(p.A0);
    return p;
}

}  // namespace

DhTransform dhTransform(const DhJoint& joint, double q) {
    return dhTransform(joint, q, std::cos(joint.alpha), std::sin(joint.alpha));
}

CompiledBaseChain::CompiledBaseChain(const BaseChain& chain) {
    // the running constant product goes into before_ until the first moving joint, then into
    // the `after` of the last moving joint
    Eigen::Matrix4d* constant = &before_;
    for (const DhJoint& joint : chain.joints) {
        const double ca = std::cos(joint.alpha), sa = std::sin(joint.alpha);
        if (joint.profile.kind == JointProfile::Kind::Constant) {
            *constant = product(*constant, true, dhMatrix(joint, joint.profile.initial, ca, sa), true);
        } else {
            moving_.push_back({joint, ca, sa, Eigen::Matrix4d::Identity()});
            constant = &moving_.back().after;
        }
    }
    *constant = product(*constant, true, chain.lastToBase, true);
    if (moving_.size() == 1) {
        // T(θ) = C0 + cos θ Cc + sin θ Cs for a rotary joint, T(d) = C0 + d Cd for a sliding one
        const MovingJoint& m = moving_[0];
        const DhJoint& j = m.joint;
        const double ca = m.cosAlpha, sa = m.sinAlpha;
        Eigen::Matrix4d C0, C1 = Eigen::Matrix4d::Zero(), C2 = Eigen::Matrix4d::Zero();
        if (j.type == DhJoint::Type::Rotary) {
            C0 << 0, 0, 0, j.a, 0, 0, -sa, -sa * j.d, 0, 0, ca, ca * j.d, 0, 0, 0, 1;
            C1(0, 0) = 1.0, C1(1, 1) = ca, C1(2, 1) = sa;     // the cos θ terms
            C2(0, 1) = -1.0, C2(1, 0) = ca, C2(2, 0) = sa;    // the sin θ terms
        } else {
            C0 = dhMatrix(j, -j.d, ca, sa);  // d = 0
            C1(1, 3) = -sa, C1(2, 3) = ca;
        }
        // before · C · after; the C1, C2 terms are derivatives' shapes (bottom row zero)
        k0_ = product(product(before_, true, C0, true), true, m.after, true);
        k1_ = product(product(before_, true, C1, false), false, m.after, true);
        k2_ = product(product(before_, true, C2, false), false, m.after, true);
        single_ = true;
    }
}

BasePose CompiledBaseChain::evaluate(double t) const {
    BasePose p;
    if (single_) {
        const DhJoint& j = moving_[0].joint;
        const JointValue psi = evaluateProfile(j.profile, t);
        if (j.type == DhJoint::Type::Rotary) {
            const double th = j.theta + psi.value, c = std::cos(th), s = std::sin(th);
            const Eigen::Matrix4d dA = c * k2_ - s * k1_;  // ∂A0/∂θ; ∂²A0/∂θ² = K0 − A0
            p.A0 = k0_ + c * k1_ + s * k2_;
            p.A0dot = psi.velocity * dA;
            p.A0ddot = psi.acceleration * dA - (psi.velocity * psi.velocity) * (c * k1_ + s * k2_);
        } else {
            p.A0 = k0_ + (j.d + psi.value) * k1_;
            p.A0dot = psi.velocity * k1_;
            p.A0ddot = psi.acceleration * k1_;
        }
        return p;
    }
    p.A0 = before_;
    bool moving = false;  // Ṗ, P̈ not known to be zero
    for (const MovingJoint& m : moving_) {
        appendJoint(p, false, moving, m.joint, m.cosAlpha, m.sinAlpha, t);
        appendConstant(p, moving, m.after);
    }
    return p;
}

BasePose evaluateBase(const BaseChain& chain, double t) {
    return chainProduct(chain, t, [](const Eigen::Matrix4d&) {});
}

std::vector<Eigen::Matrix4d> jointFrames(const BaseChain& chain, double t) {
    std::vector<Eigen::Matrix4d> frames;
    chainProduct(chain, t, [&](const Eigen::Matrix4d& f) { frames.push_back(f); });
    return frames;
}

}  // namespace rfem
