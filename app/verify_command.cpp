#include "verify_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "offscreen_images.hpp"
#include "plot/work_precision_chart.hpp"
#include "rfem/studies/atomic_file.hpp"
#include "rfem/studies/verify.hpp"

namespace rfem::app {
namespace {

// Errors at round-off at every n (the quantities the division gets exactly) are not drawn.
constexpr double kDrawnError = 1e-11;

render::RgbaImage verifyChart(const studies::VerifyResult& r, const std::string& title) {
    plot::LogChartSpec chart;
    chart.title = title;
    chart.xLabel = "n (number of moving rigid elements) [-]";
    chart.yLabel = "|rfem - theory| / |theory| [-]";
    size_t colour = 0;
    double firstError = 0.0;
    for (const studies::VerifyQuantity& q : r.quantities) {
        if (!q.available) continue;
        double largest = 0.0;
        for (double e : q.error) largest = std::max(largest, std::isfinite(e) ? e : 0.0);
        if (largest < kDrawnError) continue;
        plot::LogSeries s;
        char label[160];
        std::snprintf(label, sizeof label, "%s: order %.2f", q.label.c_str(), q.order.back());
        s.label = label;
        s.color = plot::seriesColor(colour++);
        for (size_t k = 0; k < r.ns.size(); ++k) s.x.push_back(r.ns[k]), s.y.push_back(q.error[k]);
        firstError = std::max(firstError, q.error.front());
        chart.series.push_back(s);
    }
    if (firstError > 0.0) {  // slope −2, above the lines (so as not to hide them): the order expected
        plot::LogSeries guide;
        guide.label = "slope n^-2 (guide)";
        guide.color = IM_COL32(120, 124, 132, 255);
        for (int n : r.ns) {
            const double ratio = static_cast<double>(r.ns.front()) / n;
            guide.x.push_back(n), guide.y.push_back(3.0 * firstError * ratio * ratio);
        }
        chart.series.push_back(guide);
    }
    chart.legend = plot::LegendPlace::LowerLeft;
    for (int n : r.ns) chart.xMarks.push_back(n);
    OffscreenImages offscreen(900, 660);
    return offscreen.chart([&](ImDrawList* d, ImVec2 size) { plot::drawLogLogChart(d, ImVec2(0, 0), size, chart); });
}

}  // namespace

int verifyCommand(const VerifyCommandOptions& options) {
    Scene scene;
    try {
        scene = loadScene(options.scenePath, options.overrides);
    } catch (const SceneError& e) {
        std::cerr << "rfem verify: " << e.what() << "\n";
        return 2;
    }
    const std::filesystem::path dir(options.outputDir);
    if (!options.outputDir.empty()) {
        std::error_code error;
        std::filesystem::create_directories(dir, error);
        if (!std::filesystem::is_directory(dir)) {
            std::cerr << "rfem verify: -o: cannot create the directory '" << options.outputDir
                      << "': " << error.message() << "\n";
            return 2;
        }
    }
    studies::VerifyResult result;
    try {
        result = studies::runVerify(scene);
    } catch (const std::exception& e) {
        std::cerr << "rfem verify: " << e.what() << "\n";
        return 3;
    }
    std::fputs(studies::verifyTable(result).c_str(), stdout);
    if (options.outputDir.empty()) return 0;
    try {
        studies::writeFileAtomically((dir / "verify.csv").string(), studies::verifyCsv(result));
    } catch (const std::exception& e) {
        std::cerr << "rfem verify: " << e.what() << "\n";
        return 2;
    }
    try {
        const std::string title = "rfem verify: " + (scene.title.empty() ? options.scenePath : scene.title);
        studies::writeFileAtomically((dir / "verify.png").string(), render::encodePng(verifyChart(result, title)));
    } catch (const std::exception& e) {
        std::cerr << "rfem verify: cannot render the chart: " << e.what() << "\n";
        return 4;
    }
    std::printf("\nwrote %s, %s\n", (dir / "verify.csv").c_str(), (dir / "verify.png").c_str());
    return 0;
}

}  // namespace rfem::app
