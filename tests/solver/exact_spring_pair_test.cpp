// Two SDEs' spring wrenches in lanes (exact_spring_pair.hpp) against exactSdeWrenches one at a
// time: the same bits at small and large relative rotations, and nothing written where the pair
// does not apply.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "exact_spring_pair.hpp"
#include "rotation_vector.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

using Vec3 = Eigen::Vector3d;

Vec3 randomVector(std::mt19937& rng, double size) {
    std::uniform_real_distribution<double> u(-size, size);
    return {u(rng), u(rng), u(rng)};
}

// a chain of three RFEs turned far from {r} (up to 2 rad) with relative rotations below `relative`
// rad and their SDE points nearly together, as in a bent, twisted and spinning link
std::vector<ElementPose> randomChain(std::mt19937& rng, const SpringDampingElement& a, const SpringDampingElement& b,
                                     double relative) {
    std::vector<ElementPose> pose(3);
    pose[0] = elementPose(rotationOfVector(randomVector(rng, 2.0)), randomVector(rng, 0.5));
    for (int k = 1; k < 3; ++k) {
        const SpringDampingElement& s = k == 1 ? a : b;
        const ElementPose& l = pose[k - 1];
        const Eigen::Matrix3d Rp = l.R * rotationOfVector(randomVector(rng, relative / std::sqrt(3.0)));
        const Vec3 etaL(s.etaL[0], s.etaL[1], s.etaL[2]), etaP(s.etaP[0], s.etaP[1], s.etaP[2]);
        const Vec3 up = l.u + l.turn * etaL - (Rp - Eigen::Matrix3d::Identity()) * etaP + randomVector(rng, 1e-4);
        pose[k] = elementPose(Rp, up);
    }
    return pose;
}

void expectSameBits(const ExactSdeWrenches& pair, const ExactSdeWrenches& one, int trial) {
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(pair.onL.force[i], one.onL.force[i]) << "trial " << trial << " component " << i;
        EXPECT_EQ(pair.onP.force[i], one.onP.force[i]) << "trial " << trial << " component " << i;
        EXPECT_EQ(pair.onL.torque[i], one.onL.torque[i]) << "trial " << trial << " component " << i;
        EXPECT_EQ(pair.onP.torque[i], one.onP.torque[i]) << "trial " << trial << " component " << i;
    }
}

TEST(ExactSpringPair, SameBitsAsOneAtATime) {
    // SDEs 4 and 5 of the paper's link at n = 6: the segment boundary between them, and SDE 5's
    // point offset by e from the centres
    const LinkDivision div = divideLink(test::paperSegments(), 6);
    const SpringDampingElement &a = div.springs[3], &b = div.springs[4];
    std::mt19937 rng(7);
    const ElementVelocity rest;
    // relative rotations within the one-SDE code's series (0.04 rad), past it (up to 0.5 rad:
    // both lanes or one by the closed forms), and mixed
    for (double relative : {0.04, 0.5, 0.07}) {
        for (int trial = 0; trial < 1000; ++trial) {
            const std::vector<ElementPose> pose = randomChain(rng, a, b, relative);
            ExactSdeWrenches wa, wb;
            ASSERT_TRUE(exactSpringWrenchPair(a, pose[0], pose[1], b, pose[1], pose[2], wa, wb));
            expectSameBits(wa, exactSdeWrenches(a, pose[0], pose[1], rest, rest, false, SdeRotation::RotationVector), trial);
            expectSameBits(wb, exactSdeWrenches(b, pose[1], pose[2], rest, rest, false, SdeRotation::RotationVector), trial);
            if (::testing::Test::HasFailure()) return;
        }
    }
}

TEST(ExactSpringPair, DeclinesWhereTheOneSdeCodeBranches) {
    const LinkDivision div = divideLink(test::paperSegments(), 6);
    const SpringDampingElement &a = div.springs[3], &b = div.springs[4];
    std::mt19937 rng(8);
    ExactSdeWrenches wa, wb, untouched;
    untouched.onL.force = Vec3(1.0, 2.0, 3.0);
    const std::vector<ElementPose> pose = randomChain(rng, a, b, 0.04);
    // l at rest (the clamp's pose, or any RFE at t = 0), in either lane: the one-SDE code's own branch
    wa = wb = untouched;
    EXPECT_FALSE(exactSpringWrenchPair(a, ElementPose{}, pose[1], b, pose[1], pose[2], wa, wb));
    EXPECT_FALSE(exactSpringWrenchPair(a, pose[0], pose[1], b, ElementPose{}, pose[2], wa, wb));
    EXPECT_EQ(wa.onL.force, untouched.onL.force);
    EXPECT_EQ(wb.onL.force, untouched.onL.force);
}

}  // namespace
}  // namespace rfem
