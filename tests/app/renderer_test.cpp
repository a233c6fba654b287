// The renderer under OSMesa on synthetic input: exact pixels with flat (unlit) colours.
#include <gtest/gtest.h>

#include <cmath>

#include "render/camera_framing.hpp"
#include "render/headless_context.hpp"
#include "render/renderer.hpp"

namespace rfem::render {
namespace {

constexpr int kWidth = 160, kHeight = 120;

std::array<int, 3> rgb(const RgbaImage& image, int x, int y) {
    const std::uint8_t* p = image.at(x, y);
    return {p[0], p[1], p[2]};
}

std::array<int, 3> bytes(const Eigen::Vector4f& c) {
    return {static_cast<int>(std::lround(c[0] * 255)), static_cast<int>(std::lround(c[1] * 255)),
            static_cast<int>(std::lround(c[2] * 255))};
}

void expectColor(const RgbaImage& image, int x, int y, const Eigen::Vector4f& color) {
    const auto got = rgb(image, x, y), want = bytes(color);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1) << "pixel (" << x << ", " << y << ") channel " << c;
}

// A camera looking down the −y axis... from the front: x to the right, z up.
Camera frontCamera(double distance) {
    Camera camera;
    camera.azimuth = -M_PI / 2;
    camera.elevation = 0.0;
    camera.distance = distance;
    camera.target = Eigen::Vector3d::Zero();
    return camera;
}

class RendererTest : public ::testing::Test {
protected:
    HeadlessContext context{kWidth, kHeight, 0};
    Renderer renderer;
    DrawList list;
    RenderOptions flat{false, true, 0.35f};
};

TEST_F(RendererTest, EmptyListClearsToBackground) {
    list.background = {0.2f, 0.4f, 0.6f, 1.0f};
    renderer.draw(list, frontCamera(10), {0, 0, kWidth, kHeight}, flat);
    const RgbaImage image = context.readImage();
    ASSERT_EQ(image.width, kWidth);
    ASSERT_EQ(image.height, kHeight);
    expectColor(image, 0, 0, list.background);
    expectColor(image, kWidth / 2, kHeight / 2, list.background);
}

TEST_F(RendererTest, CentredBoxCoversCentreNotCorners) {
    Box box;
    box.halfExtents = Eigen::Vector3d(1, 1, 1);
    box.color = {1.0f, 0.0f, 0.0f, 1.0f};
    list.boxes.push_back(box);
    renderer.draw(list, frontCamera(10), {0, 0, kWidth, kHeight}, flat);
    const RgbaImage image = context.readImage();
    expectColor(image, kWidth / 2, kHeight / 2, box.color);
    for (int x : {0, kWidth - 1})
        for (int y : {0, kHeight - 1}) expectColor(image, x, y, list.background);
}

TEST_F(RendererTest, OffsetBoxAppearsWhereItProjects) {
    Box box;
    box.halfExtents = Eigen::Vector3d(0.3, 0.3, 0.3);
    box.pose(0, 3) = 2.0;   // right
    box.pose(2, 3) = 1.0;   // up
    box.color = {0.0f, 0.8f, 0.4f, 1.0f};
    list.boxes.push_back(box);
    const Camera camera = frontCamera(10);
    renderer.draw(list, camera, {0, 0, kWidth, kHeight}, flat);
    const RgbaImage image = context.readImage();
    const Eigen::Vector3d centre = projectToPixel(camera, Eigen::Vector3d(2.0, 0.0, 1.0), kWidth, kHeight);
    ASSERT_GT(centre.x(), kWidth / 2 + 10);  // right of the image centre
    ASSERT_LT(centre.y(), kHeight / 2 - 5);  // above it (rows run down)
    expectColor(image, static_cast<int>(centre.x()), static_cast<int>(centre.y()), box.color);
    expectColor(image, kWidth / 2, kHeight / 2, list.background);
    // mirrored place: nothing
    expectColor(image, kWidth - static_cast<int>(centre.x()), static_cast<int>(centre.y()), list.background);
}

TEST_F(RendererTest, NearerBoxHidesFartherOne) {
    Box far, near;
    far.halfExtents = Eigen::Vector3d(1, 1, 1);
    far.color = {0.0f, 0.0f, 1.0f, 1.0f};
    far.pose(1, 3) = 3.0;  // further from the camera on −y
    near.halfExtents = Eigen::Vector3d(0.5, 0.5, 0.5);
    near.color = {1.0f, 1.0f, 0.0f, 1.0f};
    list.boxes = {near, far};  // drawing order must not matter
    renderer.draw(list, frontCamera(10), {0, 0, kWidth, kHeight}, flat);
    expectColor(context.readImage(), kWidth / 2, kHeight / 2, near.color);
}

TEST_F(RendererTest, LitBoxFacingTheLightIsBrighterThanAmbient) {
    Box box;
    box.halfExtents = Eigen::Vector3d(1, 1, 1);
    box.color = {1.0f, 1.0f, 1.0f, 1.0f};
    list.boxes.push_back(box);
    renderer.draw(list, frontCamera(10), {0, 0, kWidth, kHeight}, RenderOptions{});
    const auto centre = rgb(context.readImage(), kWidth / 2, kHeight / 2);
    EXPECT_GT(centre[0], static_cast<int>(0.35 * 255) + 20);
    EXPECT_LT(centre[0], 256);
}

TEST_F(RendererTest, LineIsDrawnInItsColour) {
    list.lines.push_back({Eigen::Vector3d(-3, 0, 0), Eigen::Vector3d(3, 0, 0), {1.0f, 1.0f, 1.0f, 1.0f}});
    const Camera camera = frontCamera(10);
    renderer.draw(list, camera, {0, 0, kWidth, kHeight}, flat);
    const RgbaImage image = context.readImage();
    // a horizontal line through the centre: some pixel of the centre column is white
    int white = 0;
    for (int y = kHeight / 2 - 2; y <= kHeight / 2 + 2; ++y)
        if (rgb(image, kWidth / 2, y) == std::array<int, 3>{255, 255, 255}) ++white;
    EXPECT_GE(white, 1);
    expectColor(image, kWidth / 2, 5, list.background);
}

TEST_F(RendererTest, ViewportLimitsDrawingAndClearing) {
    Box box;
    box.halfExtents = Eigen::Vector3d(1, 1, 1);
    box.color = {1.0f, 0.0f, 1.0f, 1.0f};
    list.boxes.push_back(box);
    DrawList other;
    other.background = {0.0f, 0.0f, 0.0f, 1.0f};
    renderer.draw(other, frontCamera(10), {0, 0, kWidth, kHeight}, flat);
    renderer.draw(list, frontCamera(10), {kWidth / 2, 0, kWidth / 2, kHeight}, flat);  // right half
    const RgbaImage image = context.readImage();
    expectColor(image, 3 * kWidth / 4, kHeight / 2, box.color);
    expectColor(image, kWidth / 4, kHeight / 2, other.background);
}

TEST(HeadlessContext, RejectsBadSizes) {
    EXPECT_THROW(HeadlessContext(0, 10), std::runtime_error);
    EXPECT_THROW(HeadlessContext(10, -1), std::runtime_error);
}

TEST(HeadlessContext, MultisampledTargetResolves) {
    HeadlessContext context(64, 48, 4);
    Renderer renderer;
    DrawList list;
    Box box;
    box.color = {0.0f, 1.0f, 0.0f, 1.0f};
    box.halfExtents = Eigen::Vector3d(1, 1, 1);
    list.boxes.push_back(box);
    renderer.draw(list, frontCamera(10), {0, 0, 64, 48}, RenderOptions{false, true, 0.35f});
    const RgbaImage image = context.readImage();
    expectColor(image, 32, 24, box.color);
    expectColor(image, 0, 0, list.background);
}

}  // namespace
}  // namespace rfem::render
