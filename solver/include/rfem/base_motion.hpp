// The prescribed motion of the base frame {r} (docs/model.md §3): a Denavit–Hartenberg chain in
// Craig's modified convention whose joint variables follow prescribed profiles ψ_j(t), and a
// fixed transform from the last joint frame to {r}. A0, Ȧ0, Ä0 are exact (no differencing).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace rfem {

/// A joint variable ψ(t) with its exact first and second derivatives. Angles in rad, lengths in m.
struct JointProfile {
    enum class Kind {
        Constant,   ///< ψ = initial.
        Cycloidal,  ///< Rest-to-rest from `initial` to `final` over [start, start+duration] (WI).
        SpinUp,     ///< Spin-up to `rate` over [start, start+duration], then constant rate (WII).
        Keyframes,  ///< Piecewise quintic Hermite through (times, values), C² continuous.
    };
    Kind kind = Kind::Constant;
    double initial = 0.0;   ///< ψ at t ≤ start [rad or m]. Example WI: π.
    double final = 0.0;     ///< Cycloidal: ψ at t ≥ start + duration. Example WI: π/2.
    double rate = 0.0;      ///< SpinUp: final rate Ω [rad/s or m/s]. Example WII: 6.
    double start = 0.0;     ///< Start time of the maneuver [s].
    double duration = 1.0;  ///< Duration T of the maneuver [s], > 0. Example: 15.
    std::vector<double> times;          ///< Keyframes: strictly increasing knot times [s].
    std::vector<double> values;         ///< Keyframes: ψ at the knots.
    std::vector<double> velocities;     ///< Keyframes: ψ̇ at the knots (empty: from neighbours).
    std::vector<double> accelerations;  ///< Keyframes: ψ̈ at the knots (empty: zero).
};

/// ψ, ψ̇, ψ̈ at one time.
struct JointValue {
    double value = 0.0;
    double velocity = 0.0;
    double acceleration = 0.0;
};

/// Evaluates a profile and its exact derivatives at time t [s].
JointValue evaluateProfile(const JointProfile& profile, double t);

/// Checks a profile's parameters; returns an empty string when valid, else what is wrong.
std::string validateProfile(const JointProfile& profile);

/// One joint of the chain: ⁱ⁻¹_iT(a_{i−1}, α_{i−1}, d_i, θ_i) with θ_i (rotary) or d_i (sliding)
/// offset by the profile's ψ_i(t).
struct DhJoint {
    enum class Type { Rotary, Sliding };
    Type type = Type::Rotary;
    double a = 0.0;      ///< a_{i−1}, link length [m].
    double alpha = 0.0;  ///< α_{i−1}, link twist [rad].
    double d = 0.0;      ///< d_i, joint offset [m]; for a sliding joint, added to ψ.
    double theta = 0.0;  ///< θ_i, joint angle [rad]; for a rotary joint, added to ψ.
    JointProfile profile;
};

/// The base chain: joints and the fixed transform from the last joint frame to {r}.
struct BaseChain {
    std::vector<DhJoint> joints;
    Eigen::Matrix4d lastToBase = Eigen::Matrix4d::Identity();  ///< ʲ_rT, a rigid transform.
};

/// Pose of {r} in {0} and its exact time derivatives at one time.
struct BasePose {
    Eigen::Matrix4d A0 = Eigen::Matrix4d::Identity();    ///< ⁰_rT [-, m].
    Eigen::Matrix4d A0dot = Eigen::Matrix4d::Zero();     ///< Ȧ0 [1/s, m/s].
    Eigen::Matrix4d A0ddot = Eigen::Matrix4d::Zero();    ///< Ä0 [1/s², m/s²].
};

/// Craig's modified DH transform (docs/model.md §3) and its first two derivatives with respect to
/// the joint variable (θ for rotary, d for sliding).
struct DhTransform {
    Eigen::Matrix4d T, dT, ddT;
};
DhTransform dhTransform(const DhJoint& joint, double jointVariable);

/// A0, Ȧ0, Ä0 of {r} at time t [s].
BasePose evaluateBase(const BaseChain& chain, double t);

/// A chain prepared for evaluation at many times, as every right-hand side does: the DH
/// matrices of joints with constant profiles and the fixed transform are multiplied into
/// constant factors once, so that evaluate(t) multiplies out only the joints that move. Equal
/// to evaluateBase(chain, t) up to rounding.
class CompiledBaseChain {
public:
    CompiledBaseChain() = default;
    explicit CompiledBaseChain(const BaseChain& chain);
    BasePose evaluate(double t) const;

private:
    struct MovingJoint {
        DhJoint joint;
        double cosAlpha = 1.0, sinAlpha = 0.0;
        Eigen::Matrix4d after = Eigen::Matrix4d::Identity();  ///< Constant product up to the next moving joint.
    };
    Eigen::Matrix4d before_ = Eigen::Matrix4d::Identity();  ///< Constant product before the first moving joint.
    std::vector<MovingJoint> moving_;
    /// One moving joint (WII): A0 = K0 + cos θ K1 + sin θ K2 (rotary) or K0 + d K1 (sliding),
    /// the constant factors on both sides multiplied in; no products left at evaluation.
    bool single_ = false;
    Eigen::Matrix4d k0_, k1_, k2_;
};

/// Frames ⁰_iT of every joint i = 1..J followed by ⁰_rT, at time t [s]: for drawing the arm.
std::vector<Eigen::Matrix4d> jointFrames(const BaseChain& chain, double t);

}  // namespace rfem
