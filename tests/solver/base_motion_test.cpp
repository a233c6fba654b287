// Base motion (docs/model.md §3): A0, Ȧ0, Ä0 of DH chains against finite differences in time, the
// paper's closed form (39), Craig's modified DH transform as a product of elementary motions,
// and the joint frames used for drawing.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_support.hpp"

namespace rfem {
namespace {

using test::kPi;

Eigen::Matrix4d rotX(double a) {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.block<3, 3>(0, 0) = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
    return T;
}
Eigen::Matrix4d rotZ(double a) {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.block<3, 3>(0, 0) = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return T;
}
Eigen::Matrix4d trans(double x, double y, double z) {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.block<3, 1>(0, 3) = Eigen::Vector3d(x, y, z);
    return T;
}

// Craig's modified DH transform, written as the product of its four elementary motions.
Eigen::Matrix4d craig(double a, double alpha, double theta, double d) {
    return rotX(alpha) * trans(a, 0, 0) * rotZ(theta) * trans(0, 0, d);
}

// Random rigid transform.
Eigen::Matrix4d randomRigid(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.block<3, 3>(0, 0) = test::randomRotation(rng);
    T.block<3, 1>(0, 3) = Eigen::Vector3d(u(rng), u(rng), u(rng));
    return T;
}

// A random chain of `joints` joints, rotary and sliding, with profiles of every moving kind.
BaseChain randomChain(std::mt19937& rng, int joints) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), ang(-kPi, kPi);
    BaseChain chain;
    for (int j = 0; j < joints; ++j) {
        DhJoint joint;
        // types alternate with period 2 and profiles with period 3: six joints meet every pair
        joint.type = j % 2 == 1 ? DhJoint::Type::Sliding : DhJoint::Type::Rotary;
        joint.a = 2 * u(rng), joint.alpha = ang(rng), joint.d = u(rng), joint.theta = ang(rng);
        JointProfile& p = joint.profile;
        switch (j % 3) {
            case 0:
                p.kind = JointProfile::Kind::Cycloidal;
                p.initial = ang(rng), p.final = ang(rng), p.start = 0.2, p.duration = 3.0;
                break;
            case 1:
                p.kind = JointProfile::Kind::SpinUp;
                p.initial = u(rng), p.rate = u(rng), p.start = 0.0, p.duration = 2.0;
                break;
            default:
                p.kind = JointProfile::Kind::Keyframes;
                p.times = {0.0, 1.1, 2.3, 4.0};
                p.values = {ang(rng), ang(rng), ang(rng), ang(rng)};
                break;
        }
        chain.joints.push_back(joint);
    }
    chain.lastToBase = randomRigid(rng);
    return chain;
}

// max |a − b| / max(max |b|, 1): relative, except near zero (e.g. a base at rest or sliding at
// constant rate) where the finite difference is pure rounding and the error is taken absolute.
double relErr(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
    return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1.0);
}

// Ȧ0 and Ä0 equal central differences in time of A0 (and Ä0 also those of Ȧ0), for random
// chains, at times inside and after the maneuvers (away from the keyframe knots).
TEST(BaseMotion, DerivativesMatchFiniteDifferencesInTime) {
    std::mt19937 rng(3);
    for (int trial = 0; trial < 8; ++trial) {
        const BaseChain chain = randomChain(rng, 2 + trial % 5);
        for (double t : {0.35, 0.8, 1.7, 2.05, 2.9, 3.6, 4.5}) {
            const BasePose p = evaluateBase(chain, t);
            const double h = 1e-4;
            const BasePose pp = evaluateBase(chain, t + h), pm = evaluateBase(chain, t - h);
            const Eigen::Matrix4d fdDot = (pp.A0 - pm.A0) / (2 * h);
            const Eigen::Matrix4d fdDdotFromA = (pp.A0 - 2 * p.A0 + pm.A0) / (h * h);
            const Eigen::Matrix4d fdDdotFromDot = (pp.A0dot - pm.A0dot) / (2 * h);
            const std::string at = "trial " + std::to_string(trial) + " t=" + std::to_string(t);
            EXPECT_LT(relErr(p.A0dot, fdDot), 1e-6) << at;
            EXPECT_LT(relErr(p.A0ddot, fdDdotFromDot), 1e-6) << at;
            EXPECT_LT(relErr(p.A0ddot, fdDdotFromA), 1e-5) << at;  // rounding ~ ε/h²
            // a pose is rigid, and its derivatives have zero bottom rows
            const Eigen::Matrix3d R = p.A0.block<3, 3>(0, 0);
            EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-13) << at;
            EXPECT_EQ(p.A0.row(3), Eigen::RowVector4d(0, 0, 0, 1)) << at;
            EXPECT_EQ(p.A0dot.row(3).norm(), 0.0) << at;
            EXPECT_EQ(p.A0ddot.row(3).norm(), 0.0) << at;
        }
    }
}

// The compiled chain (constant joints multiplied out once) equals evaluateBase at every time:
// random chains with some joints made constant, before, during and after the maneuvers (a
// cycloidal joint is at rest after its end), and the paper's manipulator.
TEST(BaseMotion, CompiledChainEqualsEvaluateBase) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> ang(-kPi, kPi);
    std::vector<BaseChain> chains;
    for (int trial = 0; trial < 10; ++trial) {
        BaseChain chain = randomChain(rng, 1 + trial % 6);
        for (size_t j = 0; j < chain.joints.size(); ++j)
            if ((j + static_cast<size_t>(trial)) % 3 == 0) {
                chain.joints[j].profile = JointProfile{};
                chain.joints[j].profile.initial = ang(rng);
            }
        chains.push_back(chain);
    }
    chains.push_back(BaseChain{});  // a fixed base
    chains.push_back(loadScene(test::scenePath("spinup.toml")).model.base);
    chains.push_back(loadScene(test::scenePath("deployment.toml")).model.base);
    for (size_t c = 0; c < chains.size(); ++c) {
        const CompiledBaseChain compiled(chains[c]);
        for (double t : {-1.0, 0.0, 0.35, 1.7, 2.9, 3.6, 4.5, 7.0, 16.0, 40.0}) {
            const BasePose a = compiled.evaluate(t), b = evaluateBase(chains[c], t);
            const std::string at = "chain " + std::to_string(c) + " t=" + std::to_string(t);
            EXPECT_LT(relErr(a.A0, b.A0), 1e-14) << at;
            EXPECT_LT(relErr(a.A0dot, b.A0dot), 1e-14) << at;
            EXPECT_LT(relErr(a.A0ddot, b.A0ddot), 1e-14) << at;
        }
    }
}

// A0 of a random chain is the product of Craig transforms built independently, times ʲ_rT.
TEST(BaseMotion, PoseIsProductOfCraigTransforms) {
    std::mt19937 rng(5);
    for (int trial = 0; trial < 5; ++trial) {
        const BaseChain chain = randomChain(rng, 3 + trial);
        for (double t : {0.0, 1.3, 2.6, 7.0}) {
            Eigen::Matrix4d A = Eigen::Matrix4d::Identity();
            for (const DhJoint& j : chain.joints) {
                const double psi = evaluateProfile(j.profile, t).value;
                const bool rotary = j.type == DhJoint::Type::Rotary;
                A = A * craig(j.a, j.alpha, j.theta + (rotary ? psi : 0.0), j.d + (rotary ? 0.0 : psi));
            }
            A = A * chain.lastToBase;
            EXPECT_LT((evaluateBase(chain, t).A0 - A).cwiseAbs().maxCoeff(), 1e-13) << "trial " << trial;
        }
    }
}

// The paper's manipulator (Table 1 with ³_rT of docs/model.md §3, L1 = L2 = 2) reproduces (39),
// with the (3,4) entry sψ2·L2, for random ψ.
TEST(BaseMotion, PaperManipulatorReproducesEquation39) {
    const double L1 = 2.0, L2 = 2.0;
    BaseChain chain;
    const double a[3] = {0.0, L1, L2}, alpha[3] = {0.0, kPi / 2, 3 * kPi / 2};
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> ang(-kPi, kPi);
    for (int j = 0; j < 3; ++j) {
        DhJoint joint;
        joint.a = a[j], joint.alpha = alpha[j];
        joint.profile.kind = JointProfile::Kind::Constant;
        chain.joints.push_back(joint);
    }
    chain.lastToBase << 0, 0, 1, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 0, 1;
    for (int trial = 0; trial < 20; ++trial) {
        const double p1 = ang(rng), p2 = ang(rng), p3 = ang(rng);
        for (int j = 0; j < 3; ++j) chain.joints[j].profile.initial = (j == 0 ? p1 : j == 1 ? p2 : p3);
        const double c1 = std::cos(p1), s1 = std::sin(p1), c2 = std::cos(p2), s2 = std::sin(p2), c3 = std::cos(p3),
                     s3 = std::sin(p3);
        Eigen::Matrix4d A39;
        A39 << c1 * s2, -c1 * c2 * s3 - s1 * c3, c1 * c2 * c3 - s1 * s3, c1 * c2 * L2 + c1 * L1,  //
            s1 * s2, -s1 * c2 * s3 + c1 * c3, s1 * c2 * c3 + c1 * s3, s1 * c2 * L2 + s1 * L1,     //
            -c2, -s2 * s3, s2 * c3, s2 * L2,                                                        //
            0, 0, 0, 1;
        const BasePose pose = evaluateBase(chain, 0.0);
        EXPECT_LT((pose.A0 - A39).cwiseAbs().maxCoeff(), 1e-13) << "psi = " << p1 << ", " << p2 << ", " << p3;
        EXPECT_EQ(pose.A0dot.norm(), 0.0);  // constant profiles: a base at rest
        EXPECT_EQ(pose.A0ddot.norm(), 0.0);
    }
}

// In the coiled position ψ = (π, π, π) with L1 = L2 the arm folds back: {r} is at the origin.
TEST(BaseMotion, PaperManipulatorCoiledPositionFoldsOntoItself) {
    const Scene scene = loadScene(test::scenePath("deployment.toml"));
    const BasePose pose = evaluateBase(scene.model.base, 0.0);
    EXPECT_LT(pose.A0.col(3).head(3).norm(), 1e-13);
    EXPECT_LT(pose.A0dot.norm(), 1e-13);   // WI starts at rest
    EXPECT_LT(pose.A0ddot.norm(), 1e-13);
}

// dhTransform is Craig's modified DH, Rx(α)·Tx(a)·Rz(θ)·Tz(d), with the joint variable added to
// θ (rotary) or d (sliding); dT and ddT equal finite differences in the joint variable.
TEST(BaseMotion, DhTransformIsCraigModifiedWithDerivatives) {
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(-2.0, 2.0), ang(-kPi, kPi);
    for (int trial = 0; trial < 40; ++trial) {
        DhJoint j;
        j.type = trial % 2 ? DhJoint::Type::Sliding : DhJoint::Type::Rotary;
        j.a = u(rng), j.alpha = ang(rng), j.d = u(rng), j.theta = ang(rng);
        const double q = trial % 2 ? u(rng) : ang(rng);
        const bool rotary = j.type == DhJoint::Type::Rotary;
        auto expected = [&](double x) {
            return craig(j.a, j.alpha, j.theta + (rotary ? x : 0.0), j.d + (rotary ? 0.0 : x));
        };
        const DhTransform dh = dhTransform(j, q);
        EXPECT_LT((dh.T - expected(q)).cwiseAbs().maxCoeff(), 1e-14) << "trial " << trial;
        const double h = 1e-4;
        const DhTransform dp = dhTransform(j, q + h), dm = dhTransform(j, q - h);
        const Eigen::Matrix4d fd1 = (dp.T - dm.T) / (2 * h), fd2 = (dp.T - 2 * dh.T + dm.T) / (h * h);
        EXPECT_LT((dh.dT - fd1).cwiseAbs().maxCoeff(), 1e-8) << "trial " << trial;
        EXPECT_LT((dh.ddT - fd2).cwiseAbs().maxCoeff(), 1e-6) << "trial " << trial;
        EXPECT_LT((dh.ddT - (dp.dT - dm.dT) / (2 * h)).cwiseAbs().maxCoeff(), 1e-8) << "trial " << trial;
        if (!rotary) {
            EXPECT_EQ(dh.ddT.norm(), 0.0) << "sliding: T is affine in d";
        }
    }
}

// docs/model.md §3 writes (1) out entry by entry; check it for one hand-picked rotary joint.
TEST(BaseMotion, DhTransformMatchesWrittenOutMatrix) {
    DhJoint j;
    j.a = 0.7, j.alpha = 0.4, j.d = -0.3, j.theta = 0.2;
    const double th = 0.2 + 1.1, ct = std::cos(th), st = std::sin(th), ca = std::cos(0.4), sa = std::sin(0.4);
    Eigen::Matrix4d T;
    T << ct, -st, 0, 0.7, st * ca, ct * ca, -sa, -sa * -0.3, st * sa, ct * sa, ca, ca * -0.3, 0, 0, 0, 1;
    EXPECT_LT((dhTransform(j, 1.1).T - T).cwiseAbs().maxCoeff(), 1e-15);
}

// jointFrames gives J + 1 frames: ⁰_iT = ⁰_1T⋯ⁱ⁻¹_iT for each joint, then ⁰_rT = A0.
TEST(BaseMotion, JointFramesEndWithBasePose) {
    std::mt19937 rng(29);
    for (int joints : {0, 1, 3, 6}) {
        const BaseChain chain = randomChain(rng, joints);
        for (double t : {0.0, 1.5, 5.0}) {
            const std::vector<Eigen::Matrix4d> frames = jointFrames(chain, t);
            ASSERT_EQ(static_cast<int>(frames.size()), joints + 1);
            Eigen::Matrix4d A = Eigen::Matrix4d::Identity();
            for (int i = 0; i < joints; ++i) {
                const DhJoint& j = chain.joints[i];
                A = A * dhTransform(j, evaluateProfile(j.profile, t).value).T;
                EXPECT_LT((frames[i] - A).cwiseAbs().maxCoeff(), 1e-13) << "frame " << i + 1;
            }
            EXPECT_LT((frames.back() - A * chain.lastToBase).cwiseAbs().maxCoeff(), 1e-13);
            EXPECT_LT((frames.back() - evaluateBase(chain, t).A0).cwiseAbs().maxCoeff(), 1e-15);
        }
    }
}

}  // namespace
}  // namespace rfem
