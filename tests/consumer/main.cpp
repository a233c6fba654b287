// Loads a scene, integrates it and prints the peak |U2|: rfem as an installed library
// (CMakeLists.txt). Usage: rfem_consumer SCENE [END_TIME]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <rfem/integrators.hpp>
#include <rfem/model.hpp>
#include <rfem/scene.hpp>
#include <rfem/studies/tip_series.hpp>

int main(int argc, char** argv) {
    if (argc < 2 || argc > 3) {
        std::fprintf(stderr, "usage: %s SCENE [END_TIME]\n", argv[0]);
        return 1;
    }
    try {
        std::vector<std::string> overrides;
        if (argc == 3) overrides.push_back(std::string("time.end=") + argv[2]);
        const rfem::Scene scene = rfem::loadScene(argv[1], overrides);
        const rfem::RunResult result = rfem::integrate(rfem::Model(scene.model), scene.solver, scene.time);
        if (result.status != rfem::RunStatus::Ok) {
            std::fprintf(stderr, "%s: %s\n", rfem::statusName(result.status).c_str(), result.message.c_str());
            return 3;
        }
        // the studies library too: the run against itself compares to zero
        rfem::studies::TipSeries series;
        for (const rfem::Sample& s : result.samples) series.t.push_back(s.t), series.tip.push_back(s.tip);
        if (rfem::studies::compareTraces(series, series).maxAbs[0] != 0.0) return 4;
        double peak = 0.0;
        for (const rfem::Sample& s : result.samples) peak = std::max(peak, std::abs(s.tip.U2));
        const double end = result.samples.empty() ? 0.0 : result.samples.back().t;
        std::printf("%s: %zu samples to t = %g s, peak |U2| %.6e m\n", scene.title.c_str(), result.samples.size(), end,
                    peak);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
}
