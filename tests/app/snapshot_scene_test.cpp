// Scene snapshots: the paper's WI at 8 s and WII at 6 s against golden PNGs, and a physics
// check on the picture: during the spin-up the link's tip lags behind the rotation.
//
// Goldens live in tests/app/golden/ (320×180). To renew them after an intended change of the
// picture: RFEM_UPDATE_GOLDEN=1 ctest -R SnapshotGolden, then look at them before committing.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <fstream>

#include "image_compare.hpp"
#include "offscreen_images.hpp"
#include "render/camera_framing.hpp"
#include "render/manipulator_draw_list.hpp"
#include "rfem/scene.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

const std::string kOutputDir = "snapshot_output";

std::string outputPath(const std::string& name) {
    ::mkdir(kOutputDir.c_str(), 0755);
    return kOutputDir + "/" + name;
}

void writeBytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

// Renders with the rfem binary and compares with tests/app/golden/<name>.png.
void expectMatchesGolden(const std::string& name, const std::string& arguments, int width = 320, int height = 180) {
    const std::string actualPath = outputPath(name + ".png");
    std::remove(actualPath.c_str());
    const std::string command = std::string(RFEM_BINARY) + " snapshot " + arguments +
                                " --width " + std::to_string(width) + " --height " + std::to_string(height) + " -q -o " + actualPath;
    ASSERT_EQ(test::runCommand(command), 0) << command;
    const render::RgbaImage actual = render::readPngFile(actualPath);
    const std::string goldenPath = std::string(RFEM_GOLDEN_DIR) + "/" + name + ".png";
    if (std::getenv("RFEM_UPDATE_GOLDEN")) {
        writeBytes(goldenPath, render::encodePng(actual));
        GTEST_SKIP() << "golden renewed: " << goldenPath;
    }
    const render::RgbaImage golden = render::readPngFile(goldenPath);
    // small differences come from rasteriser versions at edges; a moved link changes many pixels
    const test::ImageDifference d = test::compareImages(actual, golden, 40);
    ASSERT_TRUE(d.sameSize) << actual.width << "x" << actual.height << " vs golden " << golden.width << "x"
                            << golden.height;
    if (d.differingFraction > 0.005) {
        const std::string diffPath = outputPath(name + ".diff.png");
        writeBytes(diffPath, render::encodePng(d.diff));
        ADD_FAILURE() << name << ": " << 100 * d.differingFraction << "% of the pixels differ from " << goldenPath
                      << " (largest difference " << d.largest << "); see " << diffPath << " and " << actualPath;
    }
}

TEST(SnapshotGolden, DeploymentAt8Seconds) {
    expectMatchesGolden("wi_deployment_8s", test::scenePath("deployment.toml") + " --time 8");
}

TEST(SnapshotGolden, SpinUpAt6Seconds) {
    expectMatchesGolden("wii_spinup_6s", test::scenePath("spinup.toml") + " --time 6");
}

// Issue 18's views: the co-rotating camera coloured by the bending moment; at n = 60 a centre
// of RFE ticks instead of 60 merged SDE markers; the twist field in the tip camera.
TEST(SnapshotGolden, SpinUpCoRotatingBendingAt6Seconds) {
    expectMatchesGolden("wii_spinup_r_6s", test::scenePath("spinup.toml") + " --time 6 --frame r", 480, 270);
}

TEST(SnapshotGolden, SpinUpSixtyRfesCoRotatingAt6Seconds) {
    expectMatchesGolden("wii_spinup_n60_r_6s", test::scenePath("spinup.toml") + " --time 6 --frame r --set beam.n=60", 480, 270);
}

TEST(SnapshotGolden, SpinUpTwistAtTheTipAt6Seconds) {
    expectMatchesGolden("wii_spinup_tip_twist_6s", test::scenePath("spinup.toml") + " --time 6 --frame tip --color twist", 480, 270);
}

TEST(SnapshotGolden, DeploymentTipTracesAt8Seconds) {
    expectMatchesGolden("wi_deployment_traces_8s", test::scenePath("deployment.toml") + " --time 8 --plot", 640, 360);
}

// Link pixels (either RFE colour, exact since unlit) beyond `fromPixel` along `along`,
// further than `minDistance` [px]: their centroid.
Eigen::Vector2d centroidOfLinkEnd(const render::RgbaImage& image, const render::ManipulatorStyle& style,
                                  const Eigen::Vector2d& fromPixel, const Eigen::Vector2d& along, double minDistance,
                                  int& count) {
    const auto matches = [](const std::uint8_t* p, const Eigen::Vector4f& c) {
        for (int k = 0; k < 3; ++k)
            if (std::abs(p[k] - static_cast<int>(std::lround(c[k] * 255))) > 1) return false;
        return true;
    };
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    count = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            if (!matches(p, style.elementColor) && !matches(p, style.elementAltColor)) continue;
            const Eigen::Vector2d pixel(x + 0.5, y + 0.5);
            if ((pixel - fromPixel).dot(along) < minDistance) continue;
            sum += pixel;
            ++count;
        }
    return count > 0 ? Eigen::Vector2d(sum / count) : Eigen::Vector2d::Zero();
}

TEST(SnapshotPhysics, SpinUpTipLagsBehindTheRotation) {
    const Scene scene = loadScene(test::scenePath("spinup.toml"));
    const Model model(scene.model);
    const double t = 6.0;
    TimeGrid grid = scene.time;
    grid.end = t;
    RunControl control;
    control.keepStates = true;
    const RunResult run = integrate(model, scene.solver, grid, control);
    ASSERT_EQ(run.status, RunStatus::Ok) << run.message;
    ASSERT_NEAR(run.samples.back().t, t, 1e-9);

    // Look along joint 2's axis from its positive side: the spin plane is the picture plane
    // and a positive rotation about it turns counter-clockwise on screen.
    const std::vector<Eigen::Matrix4d> frames = jointFrames(model.definition().base, t);
    const Eigen::Vector3d spinAxis = frames[1].block<3, 1>(0, 2);
    render::CameraSpec spec;
    spec.azimuth = std::atan2(spinAxis.y(), spinAxis.x());
    spec.elevation = std::asin(std::clamp(spinAxis.z(), -0.999, 0.999));

    render::ManipulatorStyle style;
    style.magnify = 2.0;
    style.showSprings = false;  // markers would hide the link's pixels
    style.gridStep = 0.0;
    const render::ManipulatorDrawing rest = render::buildManipulatorDrawing(model, t, nullptr, style);
    const render::ManipulatorDrawing deformed =
        render::buildManipulatorDrawing(model, t, render::coordinatesOfState(model, run.samples.back().y).data(), style);
    render::Bounds subject = render::boxBounds(rest.list);
    subject.add(render::boxBounds(deformed.list));
    constexpr int kWidth = 480, kHeight = 360;
    const render::Camera camera = render::frameCamera(spec, subject, static_cast<double>(kWidth) / kHeight);

    app::OffscreenImages offscreen(kWidth, kHeight, 0);
    render::RenderOptions flat;
    flat.lit = false;
    const render::RgbaImage restImage = offscreen.scene(rest.list, camera, flat);
    const render::RgbaImage deformedImage = offscreen.scene(deformed.list, camera, flat);
    writeBytes(outputPath("wii_lag_rest.png"), render::encodePng(restImage));
    writeBytes(outputPath("wii_lag_deformed.png"), render::encodePng(deformedImage));

    // Kinematics alone say where "behind" is: against the velocity of the undeformed tip.
    const BasePose base = evaluateBase(model.definition().base, t);
    const double L = model.division().length;
    const Eigen::Vector3d root = base.A0.topRightCorner<3, 1>();
    const Eigen::Vector3d tip = (base.A0 * Eigen::Vector4d(0, 0, L, 1)).head<3>();
    const Eigen::Vector3d tipVelocity = (base.A0dot * Eigen::Vector4d(0, 0, L, 1)).head<3>();
    ASSERT_GT(tipVelocity.norm(), 1.0);  // it spins
    const auto pixel = [&](const Eigen::Vector3d& p) {
        return Eigen::Vector2d(render::projectToPixel(camera, p, kWidth, kHeight).head<2>());
    };
    const Eigen::Vector2d rootPx = pixel(root), tipPx = pixel(tip);
    const Eigen::Vector2d alongLink = (tipPx - rootPx).normalized();
    const Eigen::Vector2d behind = (pixel(tip - 0.1 * tipVelocity.normalized()) - tipPx).normalized();
    ASSERT_LT(std::abs(behind.dot(alongLink)), 0.2);  // the view shows the spin plane face on

    // the outer fifth of the link in both pictures
    const double minDistance = 0.8 * (tipPx - rootPx).norm();
    int restCount = 0, deformedCount = 0;
    const Eigen::Vector2d restEnd = centroidOfLinkEnd(restImage, style, rootPx, alongLink, minDistance, restCount);
    const Eigen::Vector2d deformedEnd =
        centroidOfLinkEnd(deformedImage, style, rootPx, alongLink, minDistance, deformedCount);
    ASSERT_GT(restCount, 20);
    ASSERT_GT(deformedCount, 20);
    // the undeformed link's end lies on the projected axis of {r}: the projection is right
    EXPECT_LT(std::abs((restEnd - rootPx).dot(Eigen::Vector2d(-alongLink.y(), alongLink.x()))), 3.0);

    const Eigen::Vector2d shift = deformedEnd - restEnd;
    // U2 at 6 s is about −0.35 m, ×2 → 0.7 m of an 8 m link: many pixels, all behind
    EXPECT_GT(shift.dot(behind), 0.03 * (tipPx - rootPx).norm())
        << "tip end moved by (" << shift.transpose() << ") px; behind is (" << behind.transpose() << ")";
    EXPECT_GT(shift.dot(behind), 0.8 * shift.norm());
}

// Issue 18: in the co-rotating camera ({r}) the steadily spinning link of WII stands still, so
// snapshots half a second apart (3 rad of spin) are the same picture within a few % of the
// pixels (the caption's band and the colour bar aside); in the fixed camera ({0}) they are not.
TEST(SnapshotPhysics, CoRotatingCameraHoldsTheSteadySpinStill) {
    const auto shot = [&](const std::string& frame, const std::string& time) {
        const std::string file = outputPath("wii_frame_" + frame + "_" + time + ".png");
        const std::string command = std::string(RFEM_BINARY) + " snapshot " + test::scenePath("spinup.toml") +
                                    " --time " + time + " --frame " + frame + " --size 320x180 -q -o " + file;
        EXPECT_EQ(test::runCommand(command), 0) << command;
        // the caption (its time) and the colour bar's numbers are meant to differ: not compared
        render::RgbaImage image = render::readPngFile(file);
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                if (y < 24 || x > image.width - 72)
                    for (int c = 0; c < 4; ++c) image.at(x, y)[c] = 0;
        return image;
    };
    const double coRotating = test::compareImages(shot("r", "20"), shot("r", "20.5"), 40).differingFraction;
    const double fixed = test::compareImages(shot("0", "20"), shot("0", "20.5"), 40).differingFraction;
    std::printf("pixels differing between t = 20 s and 20.5 s: {r} %.2f %%, {0} %.2f %%\n", 100 * coRotating, 100 * fixed);
    EXPECT_LT(coRotating, 0.03);
    EXPECT_GT(fixed, 0.015);  // the link covers some 5 % of the picture: it moved off half of it
    EXPECT_GT(fixed, 3.0 * coRotating);
}

// Framing on rendered pixels (the camera maths: camera_frames_test): for n = 1, 6, 60, 600 and
// links of 0.5 m and 80 m, the link's pixels in an {r} snapshot span 40–95 % of the picture's
// width or height (448×160: the viewer's 3D area at 1600×900, scaled). At rest (t = 0), so
// that no n = 600 solve is needed; flat colours, so that the link's pixels are exact.
TEST(SnapshotPhysics, TheLinkFillsThePictureAtAnyRfeCountAndLength) {
    const render::ManipulatorStyle style;
    for (int n : {1, 6, 60, 600})
        for (double length : {0.5, 80.0}) {
            const std::string name = "framing_n" + std::to_string(n) + "_L" + std::to_string(static_cast<int>(length * 10));
            const std::string file = outputPath(name + ".png");
            char sets[200];
            std::snprintf(sets, sizeof sets, " --set beam.n=%d --set beam.segments[0].length=%.9g --set beam.segments[1].length=%.9g",
                          n, length / 3.0, 2.0 * length / 3.0);
            const std::string command = std::string(RFEM_BINARY) + " snapshot " + test::scenePath("spinup.toml") +
                                        " --time 0 --frame r --flat --color none --samples 0 --size 448x160 -q -o " + file + sets;
            ASSERT_EQ(test::runCommand(command), 0) << command;
            const render::RgbaImage image = render::readPngFile(file);
            int x0 = image.width, x1 = -1, y0 = image.height, y1 = -1;
            for (int y = 0; y < image.height; ++y)
                for (int x = 0; x < image.width; ++x) {
                    const std::uint8_t* p = image.at(x, y);
                    bool link = false;
                    for (const Eigen::Vector4f& c : {style.elementColor, style.elementAltColor}) {
                        bool same = true;
                        for (int k = 0; k < 3; ++k) same &= std::abs(p[k] - static_cast<int>(std::lround(c[k] * 255))) <= 1;
                        link |= same;
                    }
                    if (link) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
                }
            ASSERT_GE(x1, x0) << name << ": no link pixels";
            const double width = (x1 - x0 + 1.0) / image.width, height = (y1 - y0 + 1.0) / image.height;
            std::printf("%s: link pixels span %.0f %% x %.0f %%\n", name.c_str(), 100 * width, 100 * height);
            EXPECT_GE(std::max(width, height), 0.40) << name;
            EXPECT_LE(std::max(width, height), 0.95) << name;
        }
}

// The budget: a 1280×720 snapshot of an n = 6 scene renders in under 1 s on 2 cores without
// the solve (context, drawing, read-back, PNG). Asserted with slack for shared machines; the
// measured time is printed.
TEST(SnapshotPerformance, HdSnapshotOfSixRfesWithoutTheSolve) {
    const Scene scene = loadScene(test::scenePath("deployment.toml"));
    const Model model(scene.model);
    ASSERT_EQ(model.rfeCount(), 6);
    std::vector<double> q(static_cast<size_t>(model.dofs()), 0.0);
    for (size_t k = 0; k < q.size(); ++k) q[k] = 1e-3 * static_cast<double>(k % 6);  // some deformation
    const auto start = std::chrono::steady_clock::now();
    const render::ManipulatorDrawing drawing = render::buildManipulatorDrawing(model, 8.0, q.data());
    render::CameraSpec spec;
    const render::Camera camera = render::frameCamera(spec, render::boxBounds(drawing.list), 1280.0 / 720.0);
    app::OffscreenImages offscreen(1280, 720, 4);
    const render::RgbaImage image = offscreen.scene(drawing.list, camera, {}, "caption");
    const std::string png = render::encodePng(image);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("1280x720 snapshot of n = 6 without the solve: %.3f s\n", seconds);
    EXPECT_GT(png.size(), 1000u);
    EXPECT_LT(seconds, 2.0);
}

}  // namespace
}  // namespace rfem
