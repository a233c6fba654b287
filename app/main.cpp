// rfem: the command-line front of the solver.
//   rfem run SCENE [-o traces.csv] [--set key=value ...]
//   rfem snapshot SCENE --time T -o out.png [--plot] [--camera iso] [--magnify 10] ...
//   rfem view [SCENE] [--set key=value ...] [--frames N --screenshot out.png]
//   rfem bench SCENE -o DIR [--methods m1,m2] [--n 6,12,24] [--budget S] [--set key=value ...]
// Exit status: 0 ok, 1 usage, 2 bad input, 3 numerical failure, 4 cannot render.
#include <CLI/CLI.hpp>

#include "bench_command.hpp"
#include "render/camera_framing.hpp"
#include "run_command.hpp"
#include "snapshot_command.hpp"
#include "view_command.hpp"

int main(int argc, char** argv) {
    CLI::App cli{"rfem: flexible manipulator links by the Rigid Finite Element Method"};
    cli.require_subcommand(1);

    rfem::app::RunCommandOptions run;
    CLI::App* runCmd = cli.add_subcommand("run", "Integrate a scene headless and write its tip traces");
    runCmd->add_option("scene", run.scenePath, "Scene file (TOML)")->required();
    runCmd->add_option("-o,--output", run.outputPath, "CSV file for the traces t,U2,U3,theta,U,...");
    runCmd->add_option("--set", run.overrides, "Override a scene key: dotted.key=value (repeatable)");
    runCmd->add_flag("-q,--quiet", run.quiet, "No summary");

    rfem::app::SnapshotCommandOptions snap;
    CLI::App* snapCmd = cli.add_subcommand(
        "snapshot", "Render the manipulator (or the tip traces) at a time into a PNG, offscreen (no display)");
    snapCmd->add_option("scene", snap.scenePath, "Scene file (TOML)")->required();
    snapCmd->add_option("-o,--output", snap.outputPath, "PNG file; a sequence writes NAME_0000.png, ...")->required();
    snapCmd->add_option("--time", snap.time, "Time to show [s]; with --every, the last time");
    snapCmd->add_option("--times", snap.timesList, "Times to show [s], comma separated: a numbered sequence");
    snapCmd->add_option("--every", snap.every, "Show every DT [s] from 0 to --time (or the scene's end)");
    snapCmd->add_option("--width", snap.width, "Image width [px]")->capture_default_str();
    snapCmd->add_option("--height", snap.height, "Image height [px]")->capture_default_str();
    snapCmd->add_option("--camera", snap.camera,
                        "Preset (" + rfem::render::cameraPresetNames() +
                            ") or az,el,dist in degrees, degrees, metres (dist 0: frame the arm)")
        ->capture_default_str();
    snapCmd->add_option("--magnify", snap.magnify, "Deformation scale in the picture: a number (1: true scale) or auto (up to 10, tip moved at most L/10)")
        ->capture_default_str();
    snapCmd->add_flag("--plot", snap.plot, "Render the tip traces U2, U3, theta, U up to T instead of the 3D view");
    snapCmd->add_option("--traces", snap.tracesPath, "With --plot: take the traces from this CSV of 'rfem run'");
    snapCmd->add_option("--set", snap.overrides, "Override a scene key: dotted.key=value (repeatable)");
    snapCmd->add_option("--samples", snap.samples, "Multisampling samples, 0 for none")->capture_default_str();
    snapCmd->add_flag("--flat", snap.flat, "No lighting: boxes in their exact colours");
    snapCmd->add_flag("-q,--quiet", snap.quiet, "No report of the files written");

    rfem::app::ViewCommandOptions view;
    CLI::App* viewCmd = cli.add_subcommand("view", "Interactive viewer: 3D manipulator, tip traces, profile editor");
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

    rfem::app::BenchCommandOptions bench;
    CLI::App* benchCmd = cli.add_subcommand(
        "bench", "Work-precision study: every method over its tolerances or steps and over n, against a reference");
    benchCmd->add_option("scene", bench.scenePath, "Scene file (TOML)")->required();
    benchCmd->add_option("-o,--output", bench.outputDir, "Directory for work_precision.csv, work_precision.png, convergence.png")
        ->required();
    benchCmd->add_option("--methods", bench.methods, "Methods, comma separated")->capture_default_str();
    benchCmd->add_option("--n", bench.nList, "Numbers of RFEs, comma separated")->capture_default_str();
    benchCmd->add_option("--budget", bench.budgetSeconds, "CPU seconds per run before it is cancelled (timeout)")
        ->capture_default_str();
    benchCmd->add_option("--jobs", bench.jobs, "Runs at a time (each on its own thread)")->capture_default_str();
    benchCmd->add_option("--set", bench.overrides, "Override a scene key: dotted.key=value (repeatable)");
    benchCmd->add_flag("-q,--quiet", bench.quiet, "No progress lines");

    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return cli.exit(e) == 0 ? 0 : 1;
    }
    if (*runCmd) return rfem::app::runCommand(run);
    if (*snapCmd) return rfem::app::snapshotCommand(snap);
    if (*viewCmd) return rfem::app::viewCommand(view);
    if (*benchCmd) return rfem::app::benchCommand(bench);
    return 1;
}
