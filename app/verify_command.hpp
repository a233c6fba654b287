// `rfem verify SCENE [-o DIR]`: the scene's link against beam theory as n doubles from 3 to 96
// (studies/verify.hpp): prints the table; with -o writes DIR/verify.csv and DIR/verify.png (the
// relative errors against n with the observed orders), rendered offscreen.
#pragma once

#include <string>
#include <vector>

namespace rfem::app {

struct VerifyCommandOptions {
    std::string scenePath;
    std::string outputDir;               ///< Empty: print only.
    std::vector<std::string> overrides;  ///< "dotted.key=value" on the scene.
};

/// Exit status: 0 done, 2 bad input (scene, output directory), 3 a solve failed, 4 the chart
/// cannot be rendered.
int verifyCommand(const VerifyCommandOptions& options);

}  // namespace rfem::app
