#include "sweep_command.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "render/png_image.hpp"
#include "render/png_text.hpp"
#include "rfem/studies/provenance.hpp"
#include "rfem/analysis.hpp"
#include "rfem/scene.hpp"
#include "rfem/studies/atomic_file.hpp"
#include "rfem/studies/sweep_local.hpp"
#include "sweep/sweep_charts.hpp"
#include "sweep/sweep_mpi.hpp"

namespace rfem::app {
namespace {

std::atomic<bool> interrupted{false};
extern "C" void onInterrupt(int) { interrupted = true; }

// Ctrl-C and SIGTERM stop the sweep: the points in flight are dropped, the rows written stay.
class InterruptGuard {
public:
    InterruptGuard() {
        struct sigaction action {};
        action.sa_handler = onInterrupt;
        sigemptyset(&action.sa_mask);
        sigaction(SIGINT, &action, &oldInt_);
        sigaction(SIGTERM, &action, &oldTerm_);
    }
    ~InterruptGuard() {
        sigaction(SIGINT, &oldInt_, nullptr);
        sigaction(SIGTERM, &oldTerm_, nullptr);
    }

private:
    struct sigaction oldInt_ {}, oldTerm_ {};
};

// "[#####     ]  120/400 points, 2.1 s, ETA 4.9 s" on stderr when it is a terminal.
class SweepProgress {
public:
    explicit SweepProgress(bool quiet) : enabled_(!quiet && ::isatty(STDERR_FILENO) != 0) {}
    void update(size_t done, size_t total, size_t resumed) {
        if (!enabled_ || total == 0) return;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        if (elapsed - lastDraw_ < 0.1 && done < total) return;
        lastDraw_ = elapsed;
        const size_t ranNow = done > resumed ? done - resumed : 0, left = total - done;
        const double eta = ranNow > 0 ? elapsed / static_cast<double>(ranNow) * static_cast<double>(left) : NAN;
        const int width = 30, filled = static_cast<int>(width * done / total);
        std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu points, %.1f s, ETA %s   ", filled, "##############################",
                     width - filled, "", done, total, elapsed, std::isfinite(eta) ? (std::to_string(static_cast<int>(eta + 0.5)) + " s").c_str() : "?");
        std::fflush(stderr);
        drawn_ = true;
    }
    ~SweepProgress() {
        if (drawn_) std::fprintf(stderr, "\n");
    }

private:
    bool enabled_, drawn_ = false;
    double lastDraw_ = -1.0;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

struct Counts {
    size_t ok = 0, other = 0;
};
Counts countStatuses(const studies::CsvTable& table) {
    Counts c;
    const int status = table.column("status");
    for (const auto& row : table.rows)
        if (status >= 0 && static_cast<size_t>(status) < row.size()) (row[static_cast<size_t>(status)] == "ok" ? c.ok : c.other)++;
    return c;
}

// The first natural period of the link at rest [s] (0 for a rigid link).
double firstPeriod(const Scene& scene) {
    const double omega = lowestFrequency(Model(scene.model));
    return omega > 0 ? 2.0 * M_PI / omega : 0.0;
}

int fail(int status, const std::string& message) {
    std::fprintf(stderr, "rfem sweep: %s\n", message.c_str());
    return status;
}

}  // namespace

int sweepCommand(const SweepCommandOptions& options) {
    // everything a rank needs to know the study; under MPI every rank reads and checks the same
    Scene scene;
    studies::SweepPlan plan;
    std::vector<std::string> metrics;
    try {
        scene = loadScene(options.scenePath, options.overrides);
        plan = studies::makeSweepPlan(options.varies, options.zip);
        studies::checkSweepAxes(scene, options.scenePath, plan);
        metrics = studies::parseMetricList(options.metrics);
    } catch (const std::exception& e) {
        return fail(2, e.what());
    }
    bool plotted = false;
    for (const std::string& m : metrics) plotted |= m == options.plot;
    if (!plotted) return fail(2, "--plot " + options.plot + ": not a metric of this sweep (one of --metrics)");
    if (options.jobs < 0) return fail(2, "--jobs " + std::to_string(options.jobs) + ": give 1 or more (0: every core)");
    const int jobs = options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());

    const bool mpi = sweep::launchedByMpi();
    if (mpi && !sweep::mpiBuiltIn())
        return fail(2, "started by an MPI launcher, but this rfem was built without MPI: every rank would run the whole "
                       "sweep (install libopenmpi-dev and rebuild, or run without mpirun: --jobs uses the cores)");
    std::unique_ptr<sweep::MpiSession> session;
    if (mpi) session = std::make_unique<sweep::MpiSession>();
    const bool root = !session || session->rank() == 0;

    const std::string csvPath = options.outputDir + "/sweep.csv", pngPath = options.outputDir + "/sweep.png";
    int setup = 0;
    if (root) {
        std::error_code ec;
        std::filesystem::create_directories(options.outputDir, ec);
        if (ec || !std::filesystem::is_directory(options.outputDir))
            setup = fail(2, "-o " + options.outputDir + ": cannot create the directory" + (ec ? ": " + ec.message() : ""));
    }
    if (session) setup = session->agree(setup);
    if (setup != 0) return setup;

    studies::SweepStudy study(scene, options.scenePath, plan, metrics);
    const studies::Provenance provenance = studies::provenanceOf(options.scenePath, options.overrides, scene);
    std::string comments = studies::csvComments(provenance);
    for (const std::string& vary : options.varies) comments += "# vary: " + vary + (options.zip ? " (zip)" : "") + "\n";
    study.setProvenanceComments(comments);
    studies::SweepStore store(study, csvPath);
    size_t resumed = 0;
    if (root) {
        std::string note;
        resumed = store.resume(note);
        if (!note.empty()) std::fprintf(stderr, "rfem sweep: %s\n", note.c_str());
        if (!options.quiet) {
            std::printf("sweep     %s: %zu points (%s of %zu key%s), %s\n", options.scenePath.c_str(), study.size(),
                        plan.zip ? "zip" : "product", plan.axes.size(), plan.axes.size() == 1 ? "" : "s",
                        session ? (std::to_string(session->size()) + " MPI ranks").c_str()
                                : (std::to_string(jobs) + " thread" + (jobs == 1 ? "" : "s")).c_str());
            if (resumed > 0) std::printf("resume    %zu points from %s, %zu to run\n", resumed, csvPath.c_str(), study.size() - resumed);
            std::fflush(stdout);
        }
    }

    InterruptGuard guard;
    interrupted = false;
    SweepProgress progress(options.quiet || !root);
    studies::SweepRunOptions run;
    run.jobs = jobs;
    run.stopAfter = options.stopAfter;
    run.interrupt = &interrupted;
    run.progress = [&](size_t done, size_t total) { progress.update(done, total, resumed); };
    const auto start = std::chrono::steady_clock::now();
    size_t ran = 0;
    try {
        ran = session ? sweep::runSweepMpi(*session, study, store, run) : studies::runSweepLocal(study, store, run);
    } catch (const std::exception& e) {
        return fail(2, e.what());  // the CSV cannot be written
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!root) return 0;

    const studies::CsvTable table = studies::parseCsvTable(store.text());
    const Counts counts = countStatuses(table);
    const size_t done = store.doneCount();
    if (!options.quiet) {
        // under MPI `ran` is rank 0's share: the rows stored are every rank's
        std::printf("ran       %zu points in %.2f s wall%s; %zu ok, %zu not (their rows say why)\n",
                    session ? done - resumed : ran, wall,
                    resumed ? (" (" + std::to_string(resumed) + " resumed)").c_str() : "", counts.ok, counts.other);
        std::printf("wrote     %s\n", csvPath.c_str());
    }
    if (done < study.size())
        return fail(130, "stopped after " + std::to_string(done) + " of " + std::to_string(study.size()) +
                             " points; rerun the same command to resume");

    if (sweep::hasSweepChart(plan)) {
        sweep::SweepChartOptions chart;
        chart.metric = options.plot;
        chart.title = options.scenePath + ": " + options.plot + " over " + std::to_string(study.size()) + " points";
        const bool empty = sweep::pointsWithValues(plan, table, options.plot) == 0;
        if (empty) chart.title += ", none of which has a value (see the warning)";
        // a duration varied alone: whole periods of the link's first mode, where the residual
        // vibration of a rest-to-rest maneuver is least
        const std::string& key = plan.axes[0].key;
        if ((plan.axes.size() == 1 || plan.zip) && key.size() >= 9 && key.compare(key.size() - 9, 9, ".duration") == 0) {
            const double period = firstPeriod(scene);
            double hi = -INFINITY;
            for (double v : plan.axes[0].numbers) hi = std::max(hi, v);
            for (int k = 1; period > 0 && k * period <= hi && k < 200; ++k) chart.xMarks.push_back(k * period);
            char label[96];
            std::snprintf(label, sizeof label, "dashed: whole periods of the first mode at rest (%.4g s)", period);
            chart.marksLabel = label;
            if (!options.quiet) std::printf("period    first natural period of the link at rest %.4g s\n", period);
        }
        try {
            studies::writeFileAtomically(pngPath, render::withPngText(render::encodePng(sweep::sweepChart(plan, table, chart)),
                                                                         studies::pngText(provenance)));
        } catch (const std::exception& e) {
            return fail(4, std::string("cannot draw ") + pngPath + ": " + e.what());
        }
        if (!options.quiet) std::printf("wrote     %s\n", pngPath.c_str());
        if (empty) {
            // the residuals are taken after the joints come to rest: a run that ends before has none
            const bool residual = options.plot.rfind("residual_", 0) == 0;
            std::fflush(stdout);  // after the lines above, also where both go to one pipe
            std::fprintf(stderr, "rfem sweep: warning: the chart is empty: no point has a value of %s%s; --plot "
                                 "another metric\n", options.plot.c_str(),
                         residual ? " (the residuals are taken after the joints come to rest, t_rest_s, and "
                                    "these runs end before it: a longer time.end gives them)" : "");
        }
    } else if (!options.quiet) {
        std::printf("chart     none: a chart shows one key, --zip keys or two keys\n");
    }
    if (counts.ok == 0) return fail(3, "no point ran to its end");
    return 0;
}

}  // namespace rfem::app
