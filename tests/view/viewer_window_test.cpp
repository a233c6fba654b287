// `rfem view` in a real window under Xvfb: 120 frames of the spin-up, a screenshot of the
// whole window, and pixels that show the manipulator, the tip traces and the profile editor.
// Skipped (not failed) where xvfb-run is not installed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "render/png_image.hpp"
#include "render/png_text.hpp"
#include "test_support.hpp"

namespace {

using rfem::render::RgbaImage;

/// Pixels in [x0, x1) × [y0, y1) within `tolerance` per channel of the colour (r, g, b).
int countNear(const RgbaImage& image, int x0, int y0, int x1, int y1, int r, int g, int b, int tolerance) {
    int count = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::uint8_t* p = image.at(x, y);
            if (std::abs(p[0] - r) <= tolerance && std::abs(p[1] - g) <= tolerance && std::abs(p[2] - b) <= tolerance)
                ++count;
        }
    return count;
}

/// Pixels in the rectangle that are "warm" (red well above blue): the link's RFE boxes.
int countWarm(const RgbaImage& image, int x0, int y0, int x1, int y1) {
    int count = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::uint8_t* p = image.at(x, y);
            if (p[0] > 150 && p[0] > p[2] + 80) ++count;
        }
    return count;
}

std::string readText(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(ViewerWindow, ScreenshotShowsTheArmTheTracesAndTheEditor) {
    if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is not installed";
    const std::string shot = testing::TempDir() + "rfem_view_window_test.png";
    const std::string report = testing::TempDir() + "rfem_view_window_test.txt";
    std::remove(shot.c_str());
    const std::string command = std::string("xvfb-run -a ") + RFEM_BINARY + " view " + rfem::test::scenePath("spinup.toml") +
                                " --frames 120 --screenshot " + shot + " > " + report;
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const std::string said = readText(report);
    EXPECT_NE(said.find("rfem view: 120 frames;"), std::string::npos) << said;  // not 119 (issue 19)
    EXPECT_NE(said.find("the model panel shows all of its content"), std::string::npos) << said;

    const RgbaImage image = rfem::render::readPngFile(shot);
    ASSERT_EQ(image.width, 1600);
    ASSERT_EQ(image.height, 900);
    // the layout of viewer_app.cpp at 1600×900: 3D area x < 1120, y < ~400 (the View overlay
    // covers its top-left corner); tip traces below it; the profile editor at the right
    EXPECT_GT(countWarm(image, 450, 0, 1120, 380), 100) << "the link's RFEs in the 3D view";
    // issue 18: the link spans at least a third of the 3D area's width (coloured by the field:
    // saturated pixels, unlike the grey grid and ghost), with the colour bar at its right edge
    int first = 1120, last = -1;
    for (int x = 0; x < 980; ++x) {  // left of the colour bar
        int saturated = 0;
        for (int y = 190; y < 400; ++y) {  // below the View overlay
            const std::uint8_t* p = image.at(x, y);
            const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
            if (hi - lo > 60 && hi > 90) ++saturated;
        }
        if (saturated >= 4) first = std::min(first, x), last = std::max(last, x);
    }
    EXPECT_GT(last - first, 1120 / 3) << "the link spans x = " << first << ".." << last;
    EXPECT_GT(countNear(image, 0, 520, 1120, 860, 90, 170, 255, 40), 200) << "the U2 curve in the traces panel";
    EXPECT_GT(countNear(image, 0, 520, 1120, 860, 255, 140, 70, 40), 200) << "the U3 curve in the traces panel";
    EXPECT_GT(countNear(image, 1120, 500, 1600, 870, 120, 200, 255, 40), 100) << "psi(t) in the profile editor";
    // the screenshot's provenance text chunks: the scene it was opened from
    std::ifstream in(shot, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const rfem::render::PngText text = rfem::render::readPngText(bytes);
    ASSERT_GE(text.size(), 2u);
    EXPECT_EQ(text[0].first, "Software");
    EXPECT_EQ(text[1], (std::pair<std::string, std::string>{"rfem:scene", rfem::test::scenePath("spinup.toml")}));
}

}  // namespace
