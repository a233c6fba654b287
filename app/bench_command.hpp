// `rfem bench SCENE -o DIR`: the work-precision study. Every method over its tolerances or
// steps and over n, against a reference solution; writes DIR/work_precision.csv,
// DIR/work_precision.png, DIR/convergence.png and prints a summary (README.md, "rfem bench").
// The study itself is studies/ (runWorkPrecision); this parses, prints, draws and writes.
#pragma once

#include <string>
#include <vector>

namespace rfem::app {

struct BenchCommandOptions {
    std::string scenePath;
    std::string outputDir;
    std::string methods;                 ///< Comma separated; empty: every method of the registry.
    std::string nList = "6,12,24";       ///< Comma separated numbers of RFEs.
    double budgetSeconds = 20.0;         ///< CPU time of one run before it is cancelled.
    int jobs = 2;                        ///< Runs at a time.
    std::vector<std::string> overrides;  ///< "dotted.key=value" on the scene.
    bool quiet = false;                  ///< No progress lines.
};

/// Exit status: 0 done, 2 bad input (scene, options, output directory), 3 the reference runs
/// failed, 4 the charts cannot be rendered.
int benchCommand(const BenchCommandOptions& options);

}  // namespace rfem::app
