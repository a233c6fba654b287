#include "command_line.hpp"

#include "render/camera_framing.hpp"
#include "rfem/methods.hpp"
#include "rfem/model.hpp"
#include "rfem/studies/sweep_csv.hpp"
#include "rfem/studies/plan.hpp"

namespace rfem::app {
namespace {

// The methods and variants a scene may choose, from their registries, for the help texts.
std::string choicesHelp() {
    std::string text = "solver.method:\n";
    for (const MethodInfo& m : methodRegistry()) text += "  " + std::string(m.name) + ": " + m.summary + "\n";
    text += "model.variant:\n";
    for (const VariantInfo& v : variantRegistry()) text += "  " + std::string(v.name) + ": " + v.summary + "\n";
    return text;
}

}  // namespace

CommandLine::CommandLine() {
    app.require_subcommand(1);

    runCmd = app.add_subcommand("run", "Integrate a scene headless and write its tip traces");
    runCmd->add_option("scene", run.scenePath, "Scene file (TOML)")->required();
    runCmd->add_option("-o,--output", run.outputPath, "CSV file for the traces t,U2,U3,theta,U,...");
    runCmd->add_option("--set", run.overrides, "Override a scene key: dotted.key=value (repeatable)");
    runCmd->add_flag("-q,--quiet", run.quiet, "No summary");
    runCmd->add_flag("--dry-run", run.dryRun, "Print the estimate (rows, CSV bytes, steps, memory) and stop");
    runCmd->add_flag("--force", run.force, "Run even when the estimate exceeds the free disk space or the memory");
    runCmd->footer(choicesHelp());

    snapshotCmd = app.add_subcommand(
        "snapshot", "Render the manipulator (or the tip traces) at a time into a PNG, offscreen (no display)");
    snapshotCmd->add_option("scene", snapshot.scenePath, "Scene file (TOML)")->required();
    snapshotCmd->add_option("-o,--output", snapshot.outputPath, "PNG file; a sequence writes NAME_0000.png, ...");
    snapshotCmd->add_option("--video", snapshot.videoPath,
                            "Instead of PNGs: a video (.mp4 or .gif) of the frames of --every, encoded by ffmpeg at "
                            "1/DT frames per second");
    snapshotCmd->add_option("--size", snapshot.size, "Image size WxH [px], e.g. 640x360 (sets --width and --height)");
    snapshotCmd->add_option("--time", snapshot.time, "Time to show [s]; with --every, the last time");
    snapshotCmd->add_option("--times", snapshot.timesList, "Times to show [s], comma separated: a numbered sequence");
    snapshotCmd->add_option("--every", snapshot.every, "Show every DT [s] from 0 to --time (or the scene's end)");
    snapshotCmd->add_option("--width", snapshot.width, "Image width [px]")->capture_default_str();
    snapshotCmd->add_option("--height", snapshot.height, "Image height [px]")->capture_default_str();
    snapshotCmd->add_option("--camera", snapshot.camera,
                        "Preset (" + render::cameraPresetNames() +
                            ") or az,el,dist in degrees, degrees, metres (dist 0: frame the arm)")
        ->capture_default_str();
    snapshotCmd->add_option("--frame", snapshot.frame,
                        "Frame the camera rides in: 0 (fixed), r (the base frame {r}, co-rotating: a spinning link "
                        "stands still) or tip (follows the drawn tip)")
        ->capture_default_str();
    snapshotCmd->add_option("--color", snapshot.color,
                            "Colour the link by a field from the SDE forces: bending (moment), twist, axial (force), "
                            "energy (SDE strain energy), or none (RFEs in alternating colours)")
        ->capture_default_str();
    snapshotCmd->add_option("--trail", snapshot.trail, "Seconds of the tip's fading trail (0: none)")->capture_default_str();
    snapshotCmd->add_option("--magnify", snapshot.magnify, "Deformation scale in the picture: a number (1: true scale) or auto (up to 10, tip moved at most L/10)")
        ->capture_default_str();
    snapshotCmd->add_flag("--plot", snapshot.plot, "Render the tip traces U2, U3, theta, U up to T instead of the 3D view");
    snapshotCmd->add_option("--traces", snapshot.tracesPath, "With --plot: take the traces from this CSV of 'rfem run'");
    snapshotCmd->add_option("--set", snapshot.overrides, "Override a scene key: dotted.key=value (repeatable)");
    snapshotCmd->add_option("--samples", snapshot.samples, "Multisampling samples, 0 for none")->capture_default_str();
    snapshotCmd->add_flag("--flat", snapshot.flat, "No lighting: boxes in their exact colours");
    snapshotCmd->add_flag("-q,--quiet", snapshot.quiet, "No report of the files written");

    viewCmd = app.add_subcommand("view", "Interactive viewer: 3D manipulator, tip traces, profile editor");
    viewCmd->add_option("scene", view.scenePath, "Scene file (TOML)")->capture_default_str();
    viewCmd->add_option("--set", view.overrides, "Override a scene key: dotted.key=value (repeatable)");
    viewCmd->add_option("--frames", view.frames, "Run this many frames, then exit (playing from t = 0)")
        ->check(CLI::NonNegativeNumber);
    viewCmd->add_option("--screenshot", view.screenshotPath, "With --frames: PNG of the last frame, whole window");
    viewCmd->add_option("--seconds-per-frame", view.secondsPerFrame, "With --frames: simulated time per frame [s]")
        ->capture_default_str()->check(CLI::PositiveNumber);
    viewCmd->add_flag("--realtime", view.realtime, "With --frames: play at wall-clock speed, never wait for the solver");
    viewCmd->add_option("--magnify", view.magnify, "Deformation magnification 1..100 (1: true scale); default: auto, tip moved at most L/10")
        ->check(CLI::Range(1.0, 100.0));
    viewCmd->add_option("--msaa", view.msaaSamples, "Multisampling samples of the window (0: none)")
        ->capture_default_str()->check(CLI::Range(0, 16));
    viewCmd->add_option("--width", view.width, "Window width [px]")->capture_default_str()->check(CLI::Range(200, 8192));
    viewCmd->add_option("--height", view.height, "Window height [px]")->capture_default_str()->check(CLI::Range(200, 8192));

    benchCmd = app.add_subcommand(
        "bench", "Work-precision study: every method over its tolerances or steps and over n, against a reference");
    benchCmd->add_option("scene", bench.scenePath, "Scene file (TOML)")->required();
    benchCmd->add_option("-o,--output", bench.outputDir, "Directory for work_precision.csv, work_precision.png, convergence.png")
        ->required();
    for (const std::string& m : studies::benchMethodNames()) bench.methods += (bench.methods.empty() ? "" : ",") + m;
    benchCmd->add_option("--methods", bench.methods, "Methods, comma separated")->capture_default_str();
    benchCmd->add_option("--n", bench.nList, "Numbers of RFEs, comma separated")->capture_default_str();
    benchCmd->add_option("--budget", bench.budgetSeconds, "CPU seconds per run before it is cancelled (timeout)")
        ->capture_default_str();
    benchCmd->add_option("--jobs", bench.jobs, "Runs at a time (each on its own thread)")->capture_default_str();
    benchCmd->add_option("--set", bench.overrides, "Override a scene key: dotted.key=value (repeatable)");
    benchCmd->add_flag("-q,--quiet", bench.quiet, "No progress lines");

    sweepCmd = app.add_subcommand(
        "sweep", "Run a scene over a grid of values of its keys, on all cores or under mpirun: one CSV row per point");
    sweepCmd->add_option("scene", sweep.scenePath, "Scene file (TOML)")->required();
    sweepCmd->add_option("--vary", sweep.varies,
                         "KEY=SPEC: a scene key as --set takes it ([*]: every element, e.g. "
                         "base.joints[*].profile.duration) and its values [a,b,c], a:b:count or log:a:b:count "
                         "(repeatable: the product of all)")
        ->required();
    sweepCmd->add_option("-o,--output", sweep.outputDir, "Directory for sweep.csv and sweep.png")->required();
    sweepCmd->add_flag("--zip", sweep.zip, "Pair the values of the --vary options (all of one length) instead of their product");
    sweepCmd->add_option("--jobs", sweep.jobs, "Runs at a time, each on its own thread (0: every core)")->capture_default_str();
    sweepCmd->add_option("--metrics", sweep.metrics, "Metric columns, comma separated, or all")->capture_default_str();
    sweepCmd->add_option("--plot", sweep.plot, "The metric of the chart")->capture_default_str();
    sweepCmd->add_option("--set", sweep.overrides, "Override a scene key for every point: dotted.key=value (repeatable)");
    sweepCmd->add_flag("-q,--quiet", sweep.quiet, "No summary, no progress bar");
    sweepCmd->add_option("--stop-after", sweep.stopAfter, "For tests: stop as if killed after K points")->group("");
    sweepCmd->footer([] {  // made only for --help: every start of `rfem run` parses this command line
        std::string help = "metrics (columns of sweep.csv, README.md \"Sweeps\"):\n ";
        for (const std::string& m : studies::sweepMetricNames()) help += " " + m;
        return help + "\nUnder mpirun or srun the points are spread over the ranks (rank 0 writes).";
    });
    adviseCmd = app.add_subcommand(
        "advise", "The cheapest model (variant, n, method, dt) within --tol of the physical link; exit 5 if none is");
    adviseCmd->add_option("scene", advise.scenePath, "Scene file (TOML)")->required();
    adviseCmd->add_option("--tol", advise.tolerance, "Tolerance, relative to each trace's peak")->capture_default_str();
    adviseCmd->add_option("--traces", advise.traces, "Traces judged, comma separated")->capture_default_str();
    adviseCmd->add_option("--budget", advise.budgetSeconds, "CPU seconds per probe run before it is cancelled")
        ->capture_default_str();
    adviseCmd->add_option("--jobs", advise.jobs, "Probe runs at a time (each on its own thread)")->capture_default_str();
    adviseCmd->add_option("--write", advise.writePath, "Write the recommended scene here (the original, keys changed, commented)");
    adviseCmd->add_option("--set", advise.overrides, "Override a scene key: dotted.key=value (repeatable)");
    verifyCmd = app.add_subcommand(
        "verify", "The scene's link against beam theory (statics, frequencies) as n doubles from 3 to 96");
    verifyCmd->add_option("scene", verify.scenePath, "Scene file (TOML)")->required();
    verifyCmd->add_option("-o,--output", verify.outputDir, "Directory for verify.csv and verify.png (none: print only)");
    verifyCmd->add_option("--set", verify.overrides, "Override a scene key: dotted.key=value (repeatable)");
}

bool CommandLine::parse(int argc, char** argv, int& status) {
    try {
        app.parse(argc, argv);
        return true;
    } catch (const CLI::ParseError& e) {
        status = app.exit(e) == 0 ? 0 : 1;
        return false;
    }
}

}  // namespace rfem::app
