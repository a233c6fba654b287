// `rfem sweep SCENE --vary KEY=SPEC ... -o DIR`: one scene run over a grid of values of its keys,
// on all cores (threads) or across the ranks of an MPI job; writes DIR/sweep.csv (one row per
// point, resumable) and DIR/sweep.png (README.md, "Sweeps"). The engine is studies/ (sweep_*);
// this parses, prints, draws and writes. Runs in rfem-sweep (it draws the chart, and links MPI
// when built with it), so neither `rfem run` nor rfem-graphics loads MPI.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rfem::app {

struct SweepCommandOptions {
    std::string scenePath;
    std::string outputDir;
    std::vector<std::string> varies;     ///< "KEY=SPEC", one per --vary.
    bool zip = false;                    ///< Pair the --vary values instead of their product.
    int jobs = 0;                        ///< Threads; 0: every core.
    std::string metrics = "all";         ///< Comma separated metric columns.
    std::string plot = "residual_U2_m";  ///< The metric of the chart.
    std::vector<std::string> overrides;  ///< "dotted.key=value" on the scene, for every point.
    bool quiet = false;
    size_t stopAfter = 0;                ///< Tests: stop as if killed after this many points.
};

/// Exit status: 0 done (a failed point is a row, not an error), 1 usage, 2 bad input (scene,
/// --vary, options, output directory), 3 no point ran to its end, 4 the chart cannot be
/// rendered, 130 stopped before the end (Ctrl-C, or stopAfter): rerun to resume.
int sweepCommand(const SweepCommandOptions& options);

}  // namespace rfem::app
