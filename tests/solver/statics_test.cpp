// Statics of a clamped uniform segment (docs/model.md §7): the half-length end RFEs make the RFEM
// answers exact for a tip force (bending + shear), a tip moment, an axial force and a torque.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace rfem {
namespace {

constexpr double kLength = 8.0;

Model staticModel(int n, const Eigen::Vector3d& force, const Eigen::Vector3d& moment) {
    ModelDefinition def;
    def.segments = {test::uniformSegment(kLength)};
    def.n = n;
    def.variant = Variant::StaticLinear;
    def.loads.push_back({kLength, force, moment});
    return Model(def);
}

TipDisplacement tipUnder(const Model& model) {
    const Eigen::VectorXd q = test::staticDeflection(model);
    return model.tipDisplacement(q.data());
}

class StaticsTest : public ::testing::TestWithParam<int> {};

// u1_tip = P L³/(3 E J2) (1 − 1/(4n²)) + a1 P L/(G F), exactly for every n.
TEST_P(StaticsTest, TipForceGivesExactDiscreteFormula) {
    const int n = GetParam();
    const Segment s = test::uniformSegment(kLength);
    const double P = 3.0;
    const double expected = P * std::pow(kLength, 3) / (3.0 * s.E * s.J2) * (1.0 - 1.0 / (4.0 * n * n)) +
                            s.a1 * P * kLength / (s.G * s.F);
    const TipDisplacement tip = tipUnder(staticModel(n, {P, 0, 0}, {0, 0, 0}));
    EXPECT_NEAR(-tip.U2, expected, 1e-9 * expected);  // U2 = −u1
    // and along axis 2, with J1 and a2
    const double expected2 = P * std::pow(kLength, 3) / (3.0 * s.E * s.J1) * (1.0 - 1.0 / (4.0 * n * n)) +
                             s.a2 * P * kLength / (s.G * s.F);
    EXPECT_NEAR(-tipUnder(staticModel(n, {0, P, 0}, {0, 0, 0})).U3, expected2, 1e-9 * expected2);
}

// A tip moment about axis 2 bends the beam into the exact arc: u1 = M L²/(2 E J2).
TEST_P(StaticsTest, TipMomentIsExact) {
    const Segment s = test::uniformSegment(kLength);
    const double M = 0.5;
    const TipDisplacement tip = tipUnder(staticModel(GetParam(), {0, 0, 0}, {0, M, 0}));
    const double expected = M * kLength * kLength / (2.0 * s.E * s.J2);
    EXPECT_NEAR(-tip.U2, expected, 1e-9 * expected);
}

// An axial force stretches by P L/(E F); a torque twists by T L/(G κ).
TEST_P(StaticsTest, AxialForceAndTorqueAreExact) {
    const Segment s = test::uniformSegment(kLength);
    const double P = 100.0, T = 0.01;
    const double stretch = P * kLength / (s.E * s.F), twist = T * kLength / (s.G * s.kappa);
    EXPECT_NEAR(tipUnder(staticModel(GetParam(), {0, 0, P}, {0, 0, 0})).U, stretch, 1e-9 * stretch);
    EXPECT_NEAR(tipUnder(staticModel(GetParam(), {0, 0, 0}, {0, 0, T})).theta, twist, 1e-9 * twist);
}

INSTANTIATE_TEST_SUITE_P(Divisions, StaticsTest, ::testing::Values(1, 2, 5, 40));

// Gravity along −z of {0} with the link horizontal: the tip force formula with the distributed
// load must converge to the continuous cantilever q L⁴/(8 E J) as n grows (second order).
TEST(Statics, GravitySagConvergesToBeamTheory) {
    const Segment s = test::uniformSegment(kLength);
    const double g = 9.81, w = s.rho * s.F * g;
    const double exact = w * std::pow(kLength, 4) / (8.0 * s.E * s.J2) + s.a1 * w * kLength * kLength / (2.0 * s.G * s.F);
    std::vector<double> errors;
    for (int n : {10, 20, 40}) {
        ModelDefinition def;
        def.segments = {s};
        def.n = n;
        def.variant = Variant::StaticLinear;
        def.gravity = {-g, 0.0, 0.0};  // with A0 = I, axis 1 of {r} is x of {0}
        const Model model(def);
        errors.push_back(std::abs(tipUnder(model).U2 - exact) / exact);  // U2 = −u1 > 0
    }
    EXPECT_LT(errors.back(), 1e-3);
    EXPECT_NEAR(std::log2(errors[1] / errors[2]), 2.0, 0.2);
}

}  // namespace
}  // namespace rfem
