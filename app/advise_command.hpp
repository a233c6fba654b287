// `rfem advise SCENE [--tol 0.01] [--traces U2,U3,theta,U] [--budget S] [--write OUT.toml]`:
// the cheapest model of the scene whose estimated error against the physical link is within
// --tol on the chosen traces (studies/advisor.hpp). Prints the error budget by cause of the
// scene as given and of the recommendation, their CPU, the speed-up and a line of reasoning per
// choice; --write writes the scene with the changed keys, each with a comment saying why.
#pragma once

#include <string>
#include <vector>

namespace rfem::app {

struct AdviseCommandOptions {
    std::string scenePath;
    double tolerance = 0.01;             ///< Relative to each trace's peak.
    std::string traces = "U2,U3,theta,U";
    double budgetSeconds = 60.0;         ///< CPU of one probe run before it is cancelled.
    int jobs = 2;                        ///< Probes at a time.
    std::string writePath;               ///< The recommended scene (empty: not written).
    std::vector<std::string> overrides;  ///< "dotted.key=value" on the scene.
};

/// Exit status: 0 a recommendation meets --tol, 5 none in reach does (the closest is printed
/// and written), 2 bad input (scene, options, output file), 3 the truth cannot be formed.
int adviseCommand(const AdviseCommandOptions& options);

}  // namespace rfem::app
