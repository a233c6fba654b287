// The manipulator's draw list: RFE count, places for q = 0, magnification of the deformation.
#include <gtest/gtest.h>

#include "render/camera_framing.hpp"
#include "render/manipulator_draw_list.hpp"
#include "rfem/scene.hpp"
#include "test_support.hpp"

namespace rfem::render {
namespace {

Eigen::Vector3d centreOf(const Box& box) { return box.pose.topRightCorner<3, 1>(); }

class ManipulatorDrawListTest : public ::testing::Test {
protected:
    Scene scene = loadScene(test::scenePath("spinup.toml"));
    Model model{scene.model};
    double t = 6.0;
};

TEST_F(ManipulatorDrawListTest, OneBoxPerRfeAndOneMarkerPerSde) {
    const ManipulatorDrawing d = buildManipulatorDrawing(model, t, nullptr);
    EXPECT_EQ(d.elementCount, 7u);  // n = 6 plus the clamped RFE 0
    EXPECT_EQ(d.springCount, 6u);
    EXPECT_EQ(d.firstSpringBox, d.firstElementBox + d.elementCount);
    EXPECT_EQ(d.list.boxes.size(), d.firstSpringBox + d.springCount);
    EXPECT_GT(d.list.lines.size(), 6u);  // two frames' axes and the grid
}

TEST_F(ManipulatorDrawListTest, UndeformedRfesLineUpAlongAxis3OfR) {
    const ManipulatorDrawing d = buildManipulatorDrawing(model, t, nullptr);
    const Eigen::Matrix4d A0 = evaluateBase(model.definition().base, t).A0;
    const LinkDivision& division = model.division();
    for (size_t i = 0; i < d.elementCount; ++i) {
        const RigidElement& e = division.elements[i];
        const Box& box = d.list.boxes[d.firstElementBox + i];
        const Eigen::Vector3d expected = (A0 * Eigen::Vector4d(0, 0, 0.5 * (e.x3begin + e.x3end), 1)).head<3>();
        EXPECT_LT((centreOf(box) - expected).norm(), 1e-12) << "RFE " << i;
        EXPECT_NEAR(2 * box.halfExtents.z(), e.x3end - e.x3begin, 1e-12);
        EXPECT_LT((box.pose.topLeftCorner<3, 3>() - A0.topLeftCorner<3, 3>()).norm(), 1e-12);
    }
    // the boxes tile the link: the last one ends at L
    const Box& last = d.list.boxes[d.firstElementBox + d.elementCount - 1];
    const Eigen::Vector3d tip = (last.pose * Eigen::Vector4d(0, 0, last.halfExtents.z(), 1)).head<3>();
    EXPECT_LT((tip - (A0 * Eigen::Vector4d(0, 0, division.length, 1)).head<3>()).norm(), 1e-12);
}

TEST_F(ManipulatorDrawListTest, SpringMarkersSitAtTheSdePoints) {
    const ManipulatorDrawing d = buildManipulatorDrawing(model, t, nullptr);
    const Eigen::Matrix4d A0 = evaluateBase(model.definition().base, t).A0;
    for (size_t i = 1; i <= d.springCount; ++i) {
        // on the bending axis: offset by the segment's e along axis 2 (0 in segment 1)
        const double x3e = model.division().springs[i - 1].x3e;
        const std::vector<Segment>& segments = model.definition().segments;
        const double e = segments[segmentAt(segments, x3e)].e;
        const Eigen::Vector3d expected = (A0 * Eigen::Vector4d(0, e, x3e, 1)).head<3>();
        EXPECT_LT((centreOf(d.list.boxes[d.firstSpringBox + i - 1]) - expected).norm(), 1e-9) << "SDE " << i;
    }
}

TEST_F(ManipulatorDrawListTest, CoordinatesComeOutOfTheInterleavedState) {
    const int n = model.rfeCount();
    std::vector<double> y(static_cast<size_t>(12 * n));
    for (size_t k = 0; k < y.size(); ++k) y[k] = static_cast<double>(k);
    const std::vector<double> q = coordinatesOfState(model, y);
    ASSERT_EQ(q.size(), static_cast<size_t>(6 * n));
    EXPECT_EQ(q[0], 0.0);
    EXPECT_EQ(q[5], 5.0);
    EXPECT_EQ(q[6], 12.0);  // q_2 follows q̇_1 in y
    EXPECT_EQ(q[6 * n - 1], 12.0 * (n - 1) + 5.0);
    EXPECT_THROW(coordinatesOfState(model, std::vector<double>(5)), std::invalid_argument);
}

TEST_F(ManipulatorDrawListTest, SectionIsTheEquivalentRectangleScaled) {
    ManipulatorStyle style;
    style.sectionScale = 2.0;
    const ManipulatorDrawing d = buildManipulatorDrawing(model, t, nullptr, style);
    const Segment& first = model.definition().segments[0];
    const Box& box = d.list.boxes[d.firstElementBox];
    EXPECT_NEAR(box.halfExtents.x(), 2.0 * std::sqrt(3.0 * first.J2 / first.F), 1e-12);
    EXPECT_NEAR(box.halfExtents.y(), 2.0 * std::sqrt(3.0 * first.J1 / first.F), 1e-12);
}

TEST_F(ManipulatorDrawListTest, MagnificationScalesTheDisplacement) {
    std::vector<double> q(static_cast<size_t>(model.dofs()), 0.0);
    const int n = model.rfeCount();
    q[6 * (n - 1) + 0] = 1e-3;  // RFE n moves 1 mm along axis 1 of {r}
    const Eigen::Matrix3d R = evaluateBase(model.definition().base, t).A0.topLeftCorner<3, 3>();
    const size_t tipBox = static_cast<size_t>(n);
    const ManipulatorDrawing rest = buildManipulatorDrawing(model, t, nullptr);
    for (double magnify : {1.0, 10.0, 250.0}) {
        ManipulatorStyle style;
        style.magnify = magnify;
        const ManipulatorDrawing moved = buildManipulatorDrawing(model, t, q.data(), style);
        const Eigen::Vector3d shift = centreOf(moved.list.boxes[moved.firstElementBox + tipBox]) -
                                      centreOf(rest.list.boxes[rest.firstElementBox + tipBox]);
        EXPECT_LT((shift - magnify * 1e-3 * R.col(0)).norm(), 1e-12) << "magnify " << magnify;
        // the other RFEs stay put
        EXPECT_LT((centreOf(moved.list.boxes[moved.firstElementBox + 1]) - centreOf(rest.list.boxes[rest.firstElementBox + 1])).norm(),
                  1e-12);
    }
}

TEST_F(ManipulatorDrawListTest, RigidLinksJoinTheJointOrigins) {
    const ManipulatorDrawing d = buildManipulatorDrawing(model, t, nullptr);
    const std::vector<Eigen::Matrix4d> frames = jointFrames(model.definition().base, t);
    // links 1 and 2 of the paper (frame 1 → 2 → 3); {0} = frame 1 and frame 3 = {r} add none
    ASSERT_GE(d.firstElementBox, 2u);
    const Eigen::Vector3d o1 = frames[0].topRightCorner<3, 1>(), o2 = frames[1].topRightCorner<3, 1>(),
                          o3 = frames[2].topRightCorner<3, 1>();
    EXPECT_LT((centreOf(d.list.boxes[0]) - 0.5 * (o1 + o2)).norm(), 1e-12);
    EXPECT_NEAR(2 * d.list.boxes[0].halfExtents.z(), 2.0, 1e-12);
    EXPECT_LT((centreOf(d.list.boxes[1]) - 0.5 * (o2 + o3)).norm(), 1e-12);
}

TEST(CameraFraming, ParsesPresetsAndAngles) {
    CameraSpec spec;
    EXPECT_EQ(parseCameraSpec("top", spec), "");
    EXPECT_GT(spec.elevation, 1.5);
    EXPECT_EQ(parseCameraSpec("30,20,15", spec), "");
    EXPECT_NEAR(spec.azimuth, M_PI / 6, 1e-12);
    EXPECT_NEAR(spec.elevation, M_PI / 9, 1e-12);
    EXPECT_EQ(spec.distance, 15.0);
    EXPECT_NE(parseCameraSpec("sideways", spec), "");
    EXPECT_NE(parseCameraSpec("1,2", spec), "");
    EXPECT_NE(parseCameraSpec("1,95,3", spec), "");
    EXPECT_NE(parseCameraSpec("1,2,-3", spec), "");
    EXPECT_NE(parseCameraSpec("1,2,x", spec), "");
}

TEST(CameraFraming, FramedSubjectProjectsInsideTheImage) {
    Bounds b;
    b.add(Eigen::Vector3d(-1, 2, 0));
    b.add(Eigen::Vector3d(5, 4, 3));
    for (const char* preset : {"iso", "top", "front", "side"}) {
        CameraSpec spec;
        ASSERT_EQ(parseCameraSpec(preset, spec), "");
        const Camera camera = frameCamera(spec, b, 16.0 / 9.0);
        for (int corner = 0; corner < 8; ++corner) {
            const Eigen::Vector3d p(corner & 1 ? b.hi.x() : b.lo.x(), corner & 2 ? b.hi.y() : b.lo.y(),
                                    corner & 4 ? b.hi.z() : b.lo.z());
            const Eigen::Vector3d px = projectToPixel(camera, p, 320, 180);
            EXPECT_GE(px.x(), 0);
            EXPECT_LE(px.x(), 320);
            EXPECT_GE(px.y(), 0);
            EXPECT_LE(px.y(), 180);
        }
    }
}

TEST(CameraFraming, FrontViewHasXRightAndZUp) {
    CameraSpec spec;
    ASSERT_EQ(parseCameraSpec("front", spec), "");
    Bounds b;
    b.add(Eigen::Vector3d(-1, -1, -1));
    b.add(Eigen::Vector3d(1, 1, 1));
    const Camera camera = frameCamera(spec, b, 1.0);
    const Eigen::Vector3d centre = projectToPixel(camera, Eigen::Vector3d::Zero(), 100, 100);
    EXPECT_NEAR(centre.x(), 50, 1e-9);
    EXPECT_NEAR(centre.y(), 50, 1e-9);
    EXPECT_GT(projectToPixel(camera, Eigen::Vector3d(0.5, 0, 0), 100, 100).x(), 55);
    EXPECT_LT(projectToPixel(camera, Eigen::Vector3d(0, 0, 0.5), 100, 100).y(), 45);
}

}  // namespace
}  // namespace rfem::render
