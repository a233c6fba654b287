// The work-precision chart of rfem bench (app/bench/bench_charts.hpp), from synthetic records,
// by its pixels: with one n the legend's last entries are inside the image (the image grows
// to its rows); a run below the reference floor is drawn on the floor line, not decades below;
// a run unstable as predicted is an amber diamond with no red "failed" mark anywhere; the
// caption is drawn. The images go to bench_charts_output/ to be looked at.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <string>

#include "bench/bench_charts.hpp"
#include "plot/work_precision_chart.hpp"
#include "render/png_image.hpp"

namespace rfem::app::bench {
namespace {

using studies::BenchRecord;
using studies::BenchStatus;

void save(const render::RgbaImage& image, const std::string& name) {
    ::mkdir("bench_charts_output", 0755);
    std::ofstream("bench_charts_output/" + name, std::ios::binary) << render::encodePng(image);
}

BenchRecord ok(const std::string& family, int n, double error, double cpu) {
    BenchRecord r;
    r.method = family, r.family = family, r.n = n, r.setting = "s";
    r.maxRelError = {error, error, error, error};
    r.maxAbsError = r.maxRelError;
    r.cpuSeconds = cpu;
    return r;
}

bool isColor(const std::uint8_t* p, int r, int g, int b, int tolerance = 0) {
    return std::abs(p[0] - r) <= tolerance && std::abs(p[1] - g) <= tolerance && std::abs(p[2] - b) <= tolerance;
}

// Pixels of exactly (r, g, b) in rows [y0, y1).
int countColor(const render::RgbaImage& image, int r, int g, int b, int y0, int y1, int tolerance = 0) {
    int count = 0;
    for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
        for (int x = 0; x < image.width; ++x) count += isColor(image.at(x, y), r, g, b, tolerance) ? 1 : 0;
    return count;
}

constexpr int kPanelHeight = 660;  // bench_charts.cpp

// Ten families (more than fit in a row of one panel) and both extra markers, one n.
std::vector<BenchRecord> manyFamilies() {
    std::vector<BenchRecord> records;
    for (int f = 0; f < 10; ++f)
        for (int k = 0; k < 3; ++k)
            records.push_back(ok("family number " + std::to_string(f), 6, std::pow(10.0, -3 - f % 4 - k), 0.01 * (k + 1) * (f + 1)));
    BenchRecord predicted = ok("family number 0", 6, NAN, 0.02);
    predicted.status = BenchStatus::Unstable, predicted.predictedUnstable = true;
    records.push_back(predicted);
    return records;
}

TEST(BenchCharts, OneNLegendIsWhole) {
    const render::RgbaImage image = workPrecisionChart(manyFamilies(), {6}, {1e-9}, "legend test", "caption text");
    save(image, "one_n_legend.png");
    // the last legend entry is the amber diamond of the predicted instability: below the panel
    EXPECT_GT(countColor(image, 240, 180, 40, kPanelHeight, image.height), 10);
    // the legend box closes above the caption: its bottom border (grid colour) is a long run
    // of pixels in a row between the panel and the last 1.5 lines
    int borderRow = -1;
    for (int y = image.height - 1; y > kPanelHeight && borderRow < 0; --y) {
        int run = 0;
        for (int x = 0; x < image.width; ++x) run += isColor(image.at(x, y), 55, 60, 68) ? 1 : 0;
        if (run > image.width / 2) borderRow = y;
    }
    ASSERT_GT(borderRow, kPanelHeight) << "no legend bottom border inside the image";
    EXPECT_LT(borderRow, image.height - 16);
    // and the caption below it (its colour, in the last rows)
    EXPECT_GT(countColor(image, 150, 155, 165, borderRow + 1, image.height, 10), 20);
}

TEST(BenchCharts, UnresolvedRunsSitOnTheFloor) {
    // one family: 1e-4, 1e-6, then 1e-13 (far below the floor at 1e-8)
    std::vector<BenchRecord> records = {ok("gauss6", 6, 1e-4, 0.004), ok("gauss6", 6, 1e-6, 0.008),
                                        ok("gauss6", 6, 1e-13, 0.016)};
    const render::RgbaImage image = workPrecisionChart(records, {6}, {1e-8}, "floor test");
    save(image, "floor.png");
    // the dashed floor: the row with the most floor-coloured (200, 200, 205) pixels in the panel
    int floorRow = -1, best = 0;
    for (int y = 0; y < kPanelHeight; ++y) {
        const int c = countColor(image, 200, 200, 205, y, y + 1);
        if (c > best) best = c, floorRow = y;
    }
    ASSERT_GT(best, 100) << "no floor line";
    // the series' markers (its exact colour, the palette's first) reach no lower than just
    // below the floor; 1e-13 would be five decades (hundreds of pixels) below
    int lowest = -1;
    for (int y = 0; y < kPanelHeight; ++y)
        for (int x = 0; x < image.width; ++x)
            if (isColor(image.at(x, y), 90, 170, 255)) lowest = std::max(lowest, y);
    ASSERT_GT(lowest, 0);
    EXPECT_LE(lowest, floorRow + 12) << "floor at row " << floorRow;
    // and the floor marker is in the legend
    EXPECT_GT(countColor(image, 200, 200, 205, kPanelHeight, image.height), 10);
}

TEST(BenchCharts, PredictedInstabilityIsNotDrawnAsAFailure) {
    std::vector<BenchRecord> records = {ok("rk4", 6, 1e-4, 0.01), ok("rk4", 6, 1e-6, 0.02)};
    BenchRecord over = ok("rk4", 6, NAN, 0.005);
    over.status = BenchStatus::Unstable, over.predictedUnstable = true;
    records.push_back(over);
    const render::RgbaImage image = workPrecisionChart(records, {6}, {1e-9}, "rk4 test");
    save(image, "predicted.png");
    EXPECT_EQ(countColor(image, 235, 60, 50, 0, image.height), 0) << "a red failure mark";
    EXPECT_GT(countColor(image, 240, 180, 40, 0, 5 * 13), 10) << "no amber diamond in the band";
    // the same run not meant to be unstable is a red cross
    records.back().predictedUnstable = false;
    EXPECT_GT(countColor(workPrecisionChart(records, {6}, {1e-9}, "rk4 test"), 235, 60, 50, 0, kPanelHeight), 10);
}

}  // namespace
}  // namespace rfem::app::bench
