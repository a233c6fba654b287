// `rfem view [SCENE] [--set key=value ...] [--frames N [--screenshot out.png]]`: the
// interactive viewer (GLFW window, Dear ImGui, the shared 3D renderer).
#pragma once

#include <string>
#include <vector>

namespace rfem::app {

struct ViewCommandOptions {
    std::string scenePath = "scenes/spinup.toml";
    std::vector<std::string> overrides;  ///< "dotted.key=value".
    int frames = 0;                      ///< > 0: run this many frames, then exit.
    std::string screenshotPath;          ///< With frames: PNG of the last frame.
    double secondsPerFrame = 0.1;        ///< With frames: simulated time per frame [s].
    bool realtime = false;               ///< With frames: play at wall-clock speed instead.
    int width = 1600, height = 900;      ///< Window size [px].
    double magnify = 0.0;                ///< Deformation magnification, 1 = true scale; 0: auto.
    int msaaSamples = 0;                 ///< Multisampling of the window; software GL pays per sample.
};

/// Exit status: 0 ok, 2 bad input (scene, override), 4 no window or GL context.
int viewCommand(const ViewCommandOptions& options);

}  // namespace rfem::app
