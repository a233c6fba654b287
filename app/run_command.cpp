#include "run_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "adequacy_report.hpp"
#include "modal_truncation.hpp"
#include "real_time_ratio.hpp"
#include "rfem/adequacy.hpp"
#include "rfem/preflight.hpp"
#include "rfem/scene.hpp"
#include "rfem/studies/provenance.hpp"
#include "rfem/studies/trace_csv.hpp"

namespace rfem::app {
namespace {

struct Peak {
    double value = 0.0, time = 0.0;
    void update(double v, double t) {
        if (std::abs(v) > value) value = std::abs(v), time = t;
    }
};

// The peaks of the tip traces and the last time, gathered as the samples come; the traces
// themselves only if asked (`keep`: a modal run, compared with the full model afterwards).
struct TraceSummary {
    Peak u2, u3, th, u;
    double simulated = 0.0;
    double peakRotation = 0.0;  // of any element, for the adequacy warnings [rad]
    bool keep = false;
    studies::TipSeries traces;
    void add(const Sample& s) {
        u2.update(s.tip.U2, s.t);
        u3.update(s.tip.U3, s.t);
        th.update(s.tip.theta, s.t);
        u.update(s.tip.U, s.t);
        simulated = s.t;
        peakRotation = std::max(peakRotation, s.elementRotation);
        if (keep) traces.t.push_back(s.t), traces.tip.push_back(s.tip);
    }
};

void printTruncation(const ModalTruncation& m, int modes) {
    if (!m.measured) {
        std::printf("truncation not measured: %s\n", m.why.c_str());
        return;
    }
    const auto& a = m.difference.maxAbs;
    const auto& rel = m.difference.maxRel;
    std::printf("truncation to %d modes: max |modal − full| U2 %.3e m, U3 %.3e m, θ %.3e rad, U %.3e m\n", modes, a[0],
                a[1], a[2], a[3]);
    std::printf("          (of the peaks: %.2e, %.2e, %.2e, %.2e; the full model by dopri5 at the same "
                "tolerances, %.3f s CPU)\n",
                rel[0], rel[1], rel[2], rel[3], m.fullCpuSeconds);
}

// A one-line bar on stderr, redrawn at most every 1% of the run.
class ProgressBar {
public:
    explicit ProgressBar(double end) : end_(end), enabled_(::isatty(STDERR_FILENO) != 0) {}
    void update(double t) {
        if (!enabled_) return;
        const int percent = static_cast<int>(100.0 * t / end_);
        if (percent == last_) return;
        last_ = percent;
        const int width = 40, filled = width * percent / 100;
        std::fprintf(stderr, "\r[%.*s%*s] %3d%%  t = %.2f s", filled, "########################################",
                     width - filled, "", percent, t);
        std::fflush(stderr);
    }
    ~ProgressBar() {
        if (enabled_ && last_ >= 0) std::fprintf(stderr, "\n");
    }

private:
    double end_;
    bool enabled_;
    int last_ = -1;
};

void printSummary(const Scene& scene, const studies::Provenance& provenance, const Model& model, const RunResult& r,
                  const TraceSummary& traces) {
    const Peak &u2 = traces.u2, &u3 = traces.u3, &th = traces.th, &u = traces.u;
    const double simulated = traces.simulated;
    std::printf("scene     %s\n", scene.title.c_str());
    std::string overrides;
    for (const std::string& o : provenance.overrides) overrides += (overrides.empty() ? "" : "; ") + o;
    std::printf("overrides %s\n", overrides.empty() ? "none" : overrides.c_str());
    std::printf("model     %s, n = %d (%d DOFs), L = %.6g m\n", variantName(model.variant()).c_str(),
                model.rfeCount(), model.dofs(), model.division().length);
    std::printf("method    %s", methodName(r.method).c_str());
    // the step asked for, and the last one taken where it differs (rounded to divide the output
    // interval, or shortened where Newton failed): a failed run's last step is not its dt
    char step[96];
    const double dt = scene.solver.dt, last = r.stats.lastStepSize;
    if (r.stats.steps > 0 && std::abs(last - dt) > 1e-12 * dt)
        std::snprintf(step, sizeof step, "dt = %.6g s (last step %.6g s)", dt, last);
    else
        std::snprintf(step, sizeof step, "dt = %.6g s", dt);
    if (fixedStepExplicit(scene.solver))
        std::printf(", %s\n", step);
    else if (r.method == Method::Newmark)
        std::printf(", %s, hht_alpha = %g, Newton rtol = %.3g\n", step, scene.solver.hhtAlpha, scene.solver.rtol);
    else if (stepsSpanOutputs(r.method))
        std::printf(", %s, Newton rtol = %.3g, atol = %.3g\n", step, scene.solver.rtol, scene.solver.atol);
    else if (r.method == Method::Static)
        std::printf(": equilibrium with the base frozen at t = 0, Newton rtol = %.3g, atol = %.3g\n", scene.solver.rtol,
                    scene.solver.atol);
    else if (r.method == Method::Modal)
        std::printf(", %d modes, rtol = %.3g, atol = %.3g\n", scene.solver.modes, scene.solver.rtol, scene.solver.atol);
    else
        std::printf(", rtol = %.3g, atol = %.3g, jacobian %s\n", scene.solver.rtol, scene.solver.atol,
                    scene.model.variant == Variant::Exact ? "by difference quotients (exact variant)"
                                                          : jacobianName(scene.solver.jacobian).c_str());
    if (r.stabilityLimit > 0.0)
        std::printf("stability ω_max = %.6g rad/s: %s is stable for dt < %.6g s\n", r.omegaMax, methodName(r.method).c_str(),
                    r.stabilityLimit);
    std::printf("status    %s, t = %.6g of %.6g s\n", statusName(r.status).c_str(), simulated, scene.time.end);
    std::printf("steps     %ld accepted, %ld rejected; %ld RHS, %ld Jacobian evaluations, %ld Newton iterations\n",
                r.stats.steps, r.stats.rejectedSteps, r.stats.rhsEvaluations, r.stats.jacobianEvaluations,
                r.stats.newtonIterations);
    if (r.method == Method::Static)
        std::printf("residual  %.3e N (largest unbalanced generalised force, N or N m) after %ld Newton iterations in %ld "
                    "load step(s)\n",
                    r.stats.equilibriumResidual, r.stats.newtonIterations, r.stats.steps);
    if (r.stats.reparametrizations > 0)
        std::printf("rotation  vectors of elements turned past 5π/4 re-expressed %ld times (exact variant)\n",
                    r.stats.reparametrizations);
    const std::string ratio = realTimeRatio(simulated, r.stats.cpuSeconds);
    std::printf("cpu       %.4f s%s\n", r.stats.cpuSeconds, ratio.empty() ? "" : (" (" + ratio + ")").c_str());
    std::printf("peak |U2| %.6e m at t = %.4g s\n", u2.value, u2.time);
    std::printf("peak |U3| %.6e m at t = %.4g s\n", u3.value, u3.time);
    std::printf("peak |θ|  %.6e rad at t = %.4g s\n", th.value, th.time);
    std::printf("peak |U|  %.6e m at t = %.4g s\n", u.value, u.time);
}

}  // namespace

int runCommand(const RunCommandOptions& options) {
    Scene scene;
    try {
        scene = loadScene(options.scenePath, options.overrides);
    } catch (const SceneError& e) {
        std::cerr << "rfem run: " << e.what() << "\n";
        return 2;
    }
    const bool modal = scene.solver.method == Method::Modal;
    // before the model is built: its memory is part of the estimate
    const studies::Provenance provenance = studies::provenanceOf(options.scenePath, options.overrides, scene);
    const std::string csvComments = studies::csvComments(provenance);
    PreflightRequest request;
    request.csvPath = options.outputPath;
    request.csvCommentBytes = csvComments.size();
    if (modal && !options.quiet) request.bytesPerKeptSample = sizeof(double) + sizeof(TipDisplacement);
    PreflightReport preflightReport = preflight(scene.model, scene.solver, scene.time, request);
    if (options.dryRun) std::fputs(describeEstimate(preflightReport.estimate, scene.solver, "estimate  ").c_str(), stdout);
    for (const PreflightFinding& w : preflightReport.warnings) std::cerr << "rfem run: warning: " << w.key << ": " << w.message << "\n";
    for (const PreflightFinding& r : preflightReport.refusals)
        std::cerr << "rfem run: " << (options.force ? "" : "refused: ") << r.key << ": " << r.message
                  << (options.force ? " (--force: run anyway)" : "; --force runs it anyway") << "\n";
    if (!preflightReport.refusals.empty() && !options.force) return 2;
    if (options.dryRun) return 0;

    const Model model(scene.model);
    // the samples go straight to the summary and the CSV, and are not kept
    RunResult result;
    TraceSummary traces;
    traces.keep = modal && !options.quiet;
    std::string writeError;
    try {
        std::unique_ptr<studies::TraceCsvWriter> csv;
        if (!options.outputPath.empty()) csv = std::make_unique<studies::TraceCsvWriter>(options.outputPath, studies::WriteCall{}, csvComments);
        ProgressBar bar(scene.time.end);
        std::atomic<bool> stop{false};  // the disk is full: no point in going on
        RunControl control;
        control.keepSamples = false;
        control.elementRotations = warningsNeedRotations(scene);
        control.energies = csv != nullptr;  // the CSV's columns; the summary reads none
        control.cancel = &stop;
        control.onSample = [&](const Sample& s) {
            traces.add(s);
            if (csv && !csv->add(s)) stop = true;
            bar.update(s.t);
        };
        result = integrate(model, scene.solver, scene.time, control);
        if (csv) {
            csv->finish(result);
            writeError = csv->writeError();
        }
    } catch (const std::runtime_error& e) {  // the output file (the solver reports by status)
        std::cerr << "rfem run: " << e.what() << "\n";
        return 2;
    }
    if (!writeError.empty()) {
        if (!options.quiet) printSummary(scene, provenance, model, result, traces);
        std::cerr << "rfem run: " << writeError << ": the run stopped at t = " << traces.simulated
                  << " s; " << options.outputPath << " keeps the rows written whole before it\n";
        return 3;
    }
    if (!options.quiet) printSummary(scene, provenance, model, result, traces);
    printAdequacyWarnings("run", scene, model, traces.peakRotation, result.omegaMax);
    if (traces.keep && result.status == RunStatus::Ok)
        printTruncation(measureModalTruncation(model, scene, traces.traces), scene.solver.modes);
    if (result.status != RunStatus::Ok) {
        std::cerr << "rfem run: " << statusName(result.status) << ": " << result.message << "\n";
        return 3;
    }
    return 0;
}

}  // namespace rfem::app
