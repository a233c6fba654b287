// `rfem run SCENE [-o traces.csv] [--set key=value ...]`: a headless run with a summary.
#pragma once

#include <string>
#include <vector>

namespace rfem::app {

struct RunCommandOptions {
    std::string scenePath;
    std::string outputPath;              ///< CSV of the tip traces; empty: none.
    std::vector<std::string> overrides;  ///< "dotted.key=value".
    bool quiet = false;                  ///< No summary.
    bool dryRun = false;                 ///< Print the pre-flight estimate and stop.
    bool force = false;                  ///< Run even if the estimate exceeds the disk or the memory.
};

/// Exit status: 0 ran to the end (or, with dryRun, would start), 2 bad input (scene, override,
/// output path) or a run refused by its pre-flight estimate (preflight.hpp), 3 the integration
/// failed or diverged, or the disk filled (the traces up to then are still written).
int runCommand(const RunCommandOptions& options);

}  // namespace rfem::app
