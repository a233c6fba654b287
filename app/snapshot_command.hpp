// `rfem snapshot SCENE --time T -o out.png ...`: solves the scene up to T and renders the
// manipulator (or, with --plot, the tip-trace panel) offscreen by OSMesa into a PNG; with
// --every DT --video out.mp4|.gif, into a video encoded by ffmpeg (video/video_encoder.hpp).
// No display needed: DISPLAY may be unset.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace rfem::app {

struct SnapshotCommandOptions {
    std::string scenePath;
    std::string outputPath;              ///< out.png; a sequence writes out_0000.png, out_0001.png, ...
    double time = std::numeric_limits<double>::quiet_NaN();  ///< --time T [s]; NaN: not given.
    std::string timesList;               ///< --times "T1,T2,..." [s]: a numbered sequence.
    double every = 0.0;                  ///< --every DT [s]: 0, DT, 2DT, ... up to T (or the scene's end).
    std::string videoPath;               ///< --video out.mp4|out.gif: the frames of --every as a video.
    std::string size;                    ///< --size WxH: sets width and height.
    int width = 1280, height = 720;      ///< [px]
    std::string camera = "iso";          ///< A preset or "az,el,dist" (degrees, degrees, metres).
    std::string color = "bending";       ///< The field the link is coloured by (link_fields.hpp), or "none".
    double trail = 2.0;                  ///< Seconds of tip trail shown (0: none).
    std::string frame = "0";             ///< The camera's frame: "0" fixed, "r" co-rotating {r}, "tip".
    /// Deformation scale in the picture: a number (1 is true scale) or "auto": the largest
    /// scale up to 10 at which the tip moves at most L/10 over the shown times, so that large
    /// deflections (WII's 0.35 m) are not exaggerated beyond recognition.
    std::string magnify = "auto";
    bool plot = false;                   ///< The tip-trace panel instead of the 3D view.
    std::string tracesPath;              ///< --traces FILE: traces for --plot from a CSV of `rfem run`.
    std::vector<std::string> overrides;  ///< "dotted.key=value".
    int samples = 4;                     ///< MSAA samples (0: none).
    bool flat = false;                   ///< Boxes unlit, in their exact colours.
    bool quiet = false;                  ///< No "wrote ..." lines.
};

/// Exit status: 0 written, 2 bad input (scene, options, output path, no ffmpeg for --video),
/// 3 the integration failed before the last requested time, 4 rendering is not possible (no
/// GL 3.3 by OSMesa, or the assets folder missing), 5 ffmpeg failed or was killed while it
/// encoded. No image or video file is left half written.
int snapshotCommand(const SnapshotCommandOptions& options);

/// "out.png", 3 → "out_0003.png".
std::string sequenceFileName(const std::string& outputPath, int index);

}  // namespace rfem::app
