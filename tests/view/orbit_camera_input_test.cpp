// Mouse → camera math of the viewer.
#include <gtest/gtest.h>

#include <cmath>

#include "view/orbit_camera_input.hpp"

namespace rfem::view {
namespace {

Eigen::Vector3d eyeOf(const render::Camera& c) {
    return c.target - c.distance * cameraBasis(c).forward;
}

TEST(OrbitCameraInput, BasisIsRightHandedAndOrthonormal) {
    render::Camera c;
    c.azimuth = 0.3, c.elevation = -0.7;
    const CameraBasis b = cameraBasis(c);
    EXPECT_NEAR(b.right.norm(), 1.0, 1e-12);
    EXPECT_NEAR(b.up.norm(), 1.0, 1e-12);
    EXPECT_NEAR(b.forward.norm(), 1.0, 1e-12);
    EXPECT_NEAR(b.right.dot(b.up), 0.0, 1e-12);
    EXPECT_NEAR(b.right.dot(b.forward), 0.0, 1e-12);
    EXPECT_LT((b.right.cross(b.up) + b.forward).norm(), 1e-12) << "forward points into the screen";
    EXPECT_GT(b.up.z(), 0.0) << "z of {0} is up on screen";
}

TEST(OrbitCameraInput, OrbitKeepsTargetAndDistanceAndClampsElevation) {
    render::Camera c;
    const Eigen::Vector3d target = c.target;
    orbit(c, Eigen::Vector2d(100.0, 0.0));
    EXPECT_NEAR(c.azimuth, 0.8 - 0.8, 1e-12);  // 100 px × 0.008 rad/px
    EXPECT_EQ(c.target, target);
    EXPECT_NEAR((eyeOf(c) - target).norm(), c.distance, 1e-12);
    orbit(c, Eigen::Vector2d(0.0, 1e5));
    EXPECT_NEAR(c.elevation, OrbitSensitivity{}.maxElevation, 1e-12) << "never flips over the pole";
    orbit(c, Eigen::Vector2d(0.0, -1e6));
    EXPECT_NEAR(c.elevation, -OrbitSensitivity{}.maxElevation, 1e-12);
}

TEST(OrbitCameraInput, PanMovesTheTargetInTheScreenPlaneByTheCursorDistance) {
    render::Camera c;
    c.fovY = 2.0 * std::atan(0.5), c.distance = 10.0;  // the view is 10 m high at the target
    const double viewportHeight = 500.0;               // so 1 px = 2 cm
    const Eigen::Vector3d before = c.target;
    const CameraBasis b = cameraBasis(c);
    pan(c, Eigen::Vector2d(50.0, -25.0), viewportHeight);
    const Eigen::Vector3d moved = c.target - before;
    EXPECT_NEAR(moved.dot(b.forward), 0.0, 1e-12);
    EXPECT_NEAR(moved.dot(b.right), -1.0, 1e-12) << "the scene follows the cursor to the right";
    EXPECT_NEAR(moved.dot(b.up), -0.5, 1e-12) << "dragging up (y < 0) lifts the scene";
    EXPECT_DOUBLE_EQ(c.distance, 10.0);
}

TEST(OrbitCameraInput, WheelZoomIsMultiplicativeAndBounded) {
    render::Camera c;
    c.distance = 10.0;
    zoom(c, 1.0);
    zoom(c, -1.0);
    EXPECT_NEAR(c.distance, 10.0, 1e-12) << "in and out again returns";
    zoom(c, 2.0);
    EXPECT_NEAR(c.distance, 10.0 * std::exp(-0.24), 1e-12);
    zoom(c, 1e4);
    EXPECT_DOUBLE_EQ(c.distance, OrbitSensitivity{}.minDistance);
}

TEST(OrbitCameraInput, PointerInputDispatchesByButton) {
    render::Camera c;
    const render::Camera start = c;
    PointerInput idle;
    idle.dragPixels = {30.0, 40.0};
    applyPointerInput(c, idle);
    EXPECT_EQ(c.azimuth, start.azimuth);
    EXPECT_EQ(c.target, start.target) << "motion without a button does nothing";
    PointerInput panning = idle;
    panning.panning = true;
    panning.viewportHeight = 600.0;
    applyPointerInput(c, panning);
    EXPECT_EQ(c.azimuth, start.azimuth);
    EXPECT_NE(c.target, start.target);
}

}  // namespace
}  // namespace rfem::view
