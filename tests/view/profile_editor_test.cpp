// Profile editing of the viewer: kind changes, keyframe dragging, and a scene edited, saved and
// loaded back unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <cmath>

#include "test_support.hpp"
#include "view/profile_editing.hpp"

namespace rfem::view {
namespace {

JointProfile threeKnots() {
    JointProfile p;
    p.kind = JointProfile::Kind::Keyframes;
    p.times = {0.0, 1.0, 2.0};
    p.values = {0.0, 1.0, 0.5};
    return p;
}

TEST(ProfileEditing, DragMovesTheKnotToTheCursor) {
    JointProfile p = threeKnots();
    EXPECT_DOUBLE_EQ(dragKnot(p, 1, 1.2, -0.3), 1.2);
    EXPECT_DOUBLE_EQ(p.times[1], 1.2);
    EXPECT_DOUBLE_EQ(p.values[1], -0.3);
    EXPECT_EQ(validateProfile(p), "");
    EXPECT_NEAR(evaluateProfile(p, 1.2).value, -0.3, 1e-12) << "the curve passes through the dragged knot";
}

TEST(ProfileEditing, DragNeverReordersKnotsOrCrossesZero) {
    JointProfile p = threeKnots();
    EXPECT_DOUBLE_EQ(dragKnot(p, 1, 5.0, 1.0), 2.0 - kMinKnotSpacing);
    EXPECT_DOUBLE_EQ(dragKnot(p, 1, -5.0, 1.0), 0.0 + kMinKnotSpacing);
    EXPECT_DOUBLE_EQ(dragKnot(p, 0, -1.0, 0.2), 0.0);
    EXPECT_DOUBLE_EQ(dragKnot(p, 2, 10.0, 0.2), 10.0) << "the last knot may move out freely";
    for (std::size_t k = 1; k < p.times.size(); ++k) EXPECT_LT(p.times[k - 1], p.times[k]);
    EXPECT_EQ(validateProfile(p), "");
}

TEST(ProfileEditing, InsertKeepsTheCurveAndRemoveKeepsTwoKnots) {
    JointProfile p = threeKnots();
    p.velocities = {0.0, 0.0, 0.0};
    const double before = evaluateProfile(p, 0.5).value;
    EXPECT_EQ(insertKnot(p, 0.5), 1);
    EXPECT_EQ(p.times.size(), 4u);
    EXPECT_EQ(p.velocities.size(), 4u);
    EXPECT_NEAR(p.values[1], before, 1e-12);
    EXPECT_EQ(insertKnot(p, 0.5 + 0.1 * kMinKnotSpacing), -1) << "too close to a knot";
    EXPECT_EQ(validateProfile(p), "");
    EXPECT_TRUE(removeKnot(p, 1));
    EXPECT_TRUE(removeKnot(p, 0));
    EXPECT_FALSE(removeKnot(p, 0)) << "a keyframe profile needs two knots";
    EXPECT_EQ(validateProfile(p), "");
}

TEST(ProfileEditing, NearestKnotHonoursTheRadii) {
    const JointProfile p = threeKnots();
    EXPECT_EQ(nearestKnot(p, 1.02, 0.98, 0.05, 0.05), 1);
    EXPECT_EQ(nearestKnot(p, 1.5, 0.7, 0.05, 0.05), -1);
}

TEST(ProfileEditing, ConvertingKeepsTheStartValueAndIsValid) {
    JointProfile spin;
    spin.kind = JointProfile::Kind::SpinUp;
    spin.initial = 0.4, spin.rate = 6.0, spin.duration = 15.0;
    for (int k = 0; k < 4; ++k) {
        const JointProfile c = convertProfile(spin, profileKindAt(k), 30.0);
        EXPECT_EQ(c.kind, profileKindAt(k));
        EXPECT_EQ(validateProfile(c), "") << profileKindNames()[k];
        EXPECT_NEAR(evaluateProfile(c, 0.0).value, 0.4, 1e-12) << profileKindNames()[k];
        EXPECT_EQ(profileKindIndex(c.kind), k);
    }
    const JointProfile keys = convertProfile(spin, JointProfile::Kind::Keyframes, 30.0);
    EXPECT_NEAR(keys.values.back(), evaluateProfile(spin, 30.0).value, 1e-9) << "knots sampled from the old curve";
}

// Issue 18: the spin-up turned into keyframes kept braking to rest at 30 s (5 knots, chord
// slopes, end velocity 0). Now the knots carry the profile's own ψ, ψ̇, ψ̈ and are refined
// until the motion stays within the tolerance, measured here on a grid 7× finer than the
// conversion's own checks, for each kind of profile.
TEST(ProfileEditing, ConvertingToKeyframesKeepsTheMotion) {
    JointProfile spin;
    spin.kind = JointProfile::Kind::SpinUp;
    spin.initial = 0.4, spin.rate = 6.0, spin.start = 1.0, spin.duration = 15.0;
    JointProfile cycloid;
    cycloid.kind = JointProfile::Kind::Cycloidal;
    cycloid.initial = 3.14159, cycloid.final = 1.5708, cycloid.duration = 15.0;
    for (const JointProfile& p : {spin, cycloid}) {
        const JointProfile keys = convertProfile(p, JointProfile::Kind::Keyframes, 30.0);
        ASSERT_EQ(validateProfile(keys), "");
        EXPECT_EQ(keys.velocities.size(), keys.times.size());
        EXPECT_EQ(keys.accelerations.size(), keys.times.size());
        double value = 0.0, rate = 0.0;
        for (int k = 0; k <= 30 * 16 * 7; ++k) {
            const double t = k / (16.0 * 7.0);
            const JointValue a = evaluateProfile(p, t), b = evaluateProfile(keys, t);
            value = std::max(value, std::abs(a.value - b.value));
            rate = std::max(rate, std::abs(a.velocity - b.velocity));
        }
        EXPECT_LT(value, 2e-6) << profileKindNames()[static_cast<size_t>(profileKindIndex(p.kind))];
        EXPECT_LT(rate, 2e-6);
        EXPECT_LT(keys.times.size(), 200u) << "refined only where needed";
        // the report says the same distance
        const ProfileDistance d = profileDistance(p, keys, 30.0);
        EXPECT_NEAR(d.value, value, 0.5 * value + 1e-12);
        EXPECT_NE(describeConversion(p, keys, 30.0).find("knots, within"), std::string::npos);
    }
    const JointProfile keys = keyframesOf(spin, 30.0);
    EXPECT_NEAR(keys.velocities.back(), 6.0, 1e-12) << "still spinning at 6 rad/s at the end";
    EXPECT_NEAR(evaluateProfile(keys, 29.0).velocity, 6.0, 1e-6);
}

TEST(ProfileEditing, SampledCurvesAndPeakRate) {
    JointProfile spin;
    spin.kind = JointProfile::Kind::SpinUp;
    spin.rate = 6.0, spin.duration = 15.0;
    const ProfileCurves c = sampleProfile(spin, 0.0, 30.0, 61);
    ASSERT_EQ(c.t.size(), 61u);
    EXPECT_DOUBLE_EQ(c.t.back(), 30.0);
    EXPECT_NEAR(c.velocity.back(), 6.0, 1e-9);
    EXPECT_NEAR(peakRate(spin, 30.0), 6.0, 1e-9);
}

TEST(ProfileEditing, EditedSceneSurvivesSaveAndLoad) {
    Scene scene = loadScene(test::scenePath("spinup.toml"));
    JointProfile& spinJoint = scene.model.base.joints.at(1).profile;
    spinJoint = convertProfile(spinJoint, JointProfile::Kind::Keyframes, scene.time.end);
    dragKnot(spinJoint, 2, 16.0, 50.0);
    insertKnot(spinJoint, 3.0);
    scene.model.base.joints.at(0).profile =
        convertProfile(scene.model.base.joints.at(0).profile, JointProfile::Kind::Cycloidal, scene.time.end);
    scene.model.n = 9;

    const Scene loaded = parseScene(sceneToToml(scene), "edited scene");
    const JointProfile& back = loaded.model.base.joints.at(1).profile;
    EXPECT_EQ(back.kind, JointProfile::Kind::Keyframes);
    EXPECT_EQ(back.times, spinJoint.times);
    EXPECT_EQ(back.values, spinJoint.values);
    EXPECT_EQ(loaded.model.base.joints.at(0).profile.kind, JointProfile::Kind::Cycloidal);
    EXPECT_DOUBLE_EQ(loaded.model.base.joints.at(0).profile.final, scene.model.base.joints.at(0).profile.final);
    EXPECT_EQ(loaded.model.n, 9);
    EXPECT_EQ(sceneToToml(loaded), sceneToToml(scene)) << "a second round trip changes nothing";
}

}  // namespace
}  // namespace rfem::view
