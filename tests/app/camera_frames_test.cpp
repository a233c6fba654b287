// Framing and camera frames, from the camera maths (no GL): for n = 1, 6, 60, 600 and links of
// 0.5 m and 80 m, the projected bounding box of the link covers 40–95 % of the picture's width
// or height, in {0} (the link swept over the maneuver) and in {r} (the link now); and the
// co-rotating frame holds a spinning link still.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "render/camera_frames.hpp"
#include "rfem/scene.hpp"
#include "test_support.hpp"

namespace rfem::render {
namespace {

// WII with n RFEs and its link scaled to `length` (both segments in proportion).
Scene spinUpWith(int n, double length) {
    const double scale = length / 8.0;
    return loadScene(test::scenePath("spinup.toml"),
                     {"beam.n=" + std::to_string(n), "beam.segments[0].length=" + std::to_string(8.0 / 3.0 * scale),
                      "beam.segments[1].length=" + std::to_string(16.0 / 3.0 * scale)});
}

// Share of the picture's width and height that the projected corners of the RFE boxes of
// `drawings` span (their 2D bounding box), each drawing seen through `toFrame`.
Eigen::Vector2d coverage(const Camera& camera, const std::vector<ManipulatorDrawing>& drawings, CameraFrame frame,
                         int width, int height) {
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (const ManipulatorDrawing& d : drawings) {
        const Eigen::Matrix4d toFrame = cameraFrameToWorld(frame, d).inverse();
        for (std::size_t i = 0; i < d.elementCount; ++i) {
            const Box& box = d.list.boxes[d.firstElementBox + i];
            for (int corner = 0; corner < 8; ++corner) {
                const Eigen::Vector3d local((corner & 1 ? 1 : -1) * box.halfExtents.x(),
                                            (corner & 2 ? 1 : -1) * box.halfExtents.y(),
                                            (corner & 4 ? 1 : -1) * box.halfExtents.z());
                const Eigen::Vector3d p = (toFrame * box.pose * local.homogeneous()).head<3>();
                const Eigen::Vector2d px = projectToPixel(camera, p, width, height).head<2>();
                lo = lo.cwiseMin(px), hi = hi.cwiseMax(px);
            }
        }
    }
    return {(hi.x() - lo.x()) / width, (hi.y() - lo.y()) / height};
}

Eigen::Matrix4d inverse(const Eigen::Matrix4d& m) { return m.inverse(); }

class Framing : public ::testing::TestWithParam<std::tuple<int, double>> {};

TEST_P(Framing, TheLinkFillsMostOfTheView) {
    const auto [n, length] = GetParam();
    const Scene scene = spinUpWith(n, length);
    const Model model(scene.model);
    ManipulatorStyle style;
    style.gridStep = 0.0;
    style.showSprings = false;
    constexpr int kWidth = 1120, kHeight = 400;  // the viewer's 3D area at 1600×900
    const double aspect = static_cast<double>(kWidth) / kHeight;

    // {0}: the manipulator over the whole maneuver, as the viewer frames it
    std::vector<ManipulatorDrawing> run;
    for (int k = 0; k <= 120; ++k) run.push_back(buildManipulatorDrawing(model, scene.time.end * k / 120, nullptr, style));
    const std::vector<Eigen::Vector3d> runPoints = framingPoints(CameraFrame::Fixed, run);
    const Camera fixed = frameCamera(CameraSpec{}, framingSubject(CameraFrame::Fixed, run), aspect, &runPoints);
    const Eigen::Vector2d fixedCover = coverage(fixed, run, CameraFrame::Fixed, kWidth, kHeight);
    EXPECT_GE(fixedCover.maxCoeff(), 0.40) << "{0}: " << fixedCover.transpose();
    EXPECT_LE(fixedCover.maxCoeff(), 0.95) << "{0}: " << fixedCover.transpose();
    std::printf("n = %d, L = %g m: link covers {0} %.0f %% x %.0f %%, ", n, length, 100 * fixedCover.x(), 100 * fixedCover.y());

    // {r}: the link now (with some deflection, magnified as drawn)
    std::vector<double> q(static_cast<size_t>(model.dofs()), 0.0);
    for (int i = 0; i < n; ++i) q[6 * i + 1] = -0.04 * length * (i + 1.0) / n;  // a bend along axis 2
    const std::vector<ManipulatorDrawing> now{buildManipulatorDrawing(model, 20.0, q.data(), style)};
    const std::vector<Eigen::Vector3d> nowPoints = framingPoints(CameraFrame::Base, now);
    const Camera base = frameCamera(CameraSpec{}, framingSubject(CameraFrame::Base, now), aspect, &nowPoints);
    const Eigen::Vector2d baseCover = coverage(base, now, CameraFrame::Base, kWidth, kHeight);
    EXPECT_GE(baseCover.maxCoeff(), 0.40) << "{r}: " << baseCover.transpose();
    EXPECT_LE(baseCover.maxCoeff(), 0.95) << "{r}: " << baseCover.transpose();
    std::printf("{r} %.0f %% x %.0f %% of the 3D area's width x height\n", 100 * baseCover.x(), 100 * baseCover.y());
}

INSTANTIATE_TEST_SUITE_P(RfeCountsAndLengths, Framing,
                         ::testing::Combine(::testing::Values(1, 6, 60, 600), ::testing::Values(0.5, 80.0)));

TEST(CameraFrames, TheCoRotatingFrameHoldsTheSpinningLinkStill) {
    const Scene scene = loadScene(test::scenePath("spinup.toml"));
    const Model model(scene.model);
    // after the spin-up the base turns at 6 rad/s: 3 rad in half a second
    const ManipulatorDrawing a = buildManipulatorDrawing(model, 20.0, nullptr);
    const ManipulatorDrawing b = buildManipulatorDrawing(model, 20.5, nullptr);
    const auto tipIn = [](CameraFrame frame, const ManipulatorDrawing& d) {
        return Eigen::Vector3d((inverse(cameraFrameToWorld(frame, d)) * d.tip.homogeneous()).head<3>());
    };
    EXPECT_LT((tipIn(CameraFrame::Base, a) - tipIn(CameraFrame::Base, b)).norm(), 1e-9);
    EXPECT_GT((tipIn(CameraFrame::Fixed, a) - tipIn(CameraFrame::Fixed, b)).norm(), 5.0);
    EXPECT_LT(tipIn(CameraFrame::Tip, a).norm(), 1e-9);
    // in {r} the link lies along the camera frame's x, from its origin to L
    EXPECT_NEAR(tipIn(CameraFrame::Base, a).x(), model.division().length, 1e-9);
    const DrawList moved = expressedIn(a.list, cameraFrameToWorld(CameraFrame::Base, a));
    EXPECT_LT((moved.boxes[a.firstElementBox].pose.topLeftCorner<3, 3>() -
               (Eigen::Matrix3d() << 0, 0, 1, 0, 1, 0, -1, 0, 0).finished()).norm(), 1e-9);
}

TEST(CameraFrames, ParsesTheNamesAndRefusesOthers) {
    CameraFrame f = CameraFrame::Fixed;
    EXPECT_EQ(parseCameraFrame("r", f), "");
    EXPECT_EQ(f, CameraFrame::Base);
    EXPECT_EQ(parseCameraFrame("tip", f), "");
    EXPECT_EQ(f, CameraFrame::Tip);
    EXPECT_EQ(parseCameraFrame("0", f), "");
    EXPECT_EQ(f, CameraFrame::Fixed);
    EXPECT_NE(parseCameraFrame("R", f).find("use 0"), std::string::npos);
}

TEST(CameraFrames, GridSpacingFollowsTheSceneSize) {
    EXPECT_DOUBLE_EQ(niceGridStep(8.0), 1.0);
    EXPECT_DOUBLE_EQ(niceGridStep(0.5), 0.05);
    EXPECT_DOUBLE_EQ(niceGridStep(80.0), 10.0);
    EXPECT_DOUBLE_EQ(niceGridStep(13.0), 2.0);
    DrawList list;
    Bounds b;
    b.add(Eigen::Vector3d(0, 0, 0));
    b.add(Eigen::Vector3d(80, 10, 0));
    addFramedGrid(list, CameraFrame::Fixed, b, {1, 1, 1, 1});
    ASSERT_FALSE(list.lines.empty());
    EXPECT_LT(list.lines.size(), 60u);
    for (const Line& l : list.lines) EXPECT_LE(std::max(std::abs(l.a.x()), std::abs(l.b.x())), 120.0);
}

}  // namespace
}  // namespace rfem::render
