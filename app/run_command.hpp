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
};

/// Exit status: 0 ran to the end, 2 bad input (scene, override, output path), 3 the
/// integration failed or diverged (the traces up to the failure are still written).
int runCommand(const RunCommandOptions& options);

}  // namespace rfem::app
