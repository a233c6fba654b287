#include "view/run_overlays.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rfem::view {

RunPeaks peaksOf(const TraceColumns& traces) {
    RunPeaks p;
    for (std::size_t k = 0; k < traces.size(); ++k) {
        p.U2 = std::max(p.U2, std::abs(traces.U2[k]));
        p.U3 = std::max(p.U3, std::abs(traces.U3[k]));
        p.theta = std::max(p.theta, std::abs(traces.theta[k]));
        p.U = std::max(p.U, std::abs(traces.U[k]));
    }
    return p;
}

RunFailure failureOf(const ResultsView& run) {
    RunFailure f;
    if (run.phase != RunPhase::Finished || run.status == RunStatus::Ok || run.status == RunStatus::Cancelled) return f;
    f.failed = true;
    f.status = run.status;
    f.message = run.message;
    f.time = run.samples.empty() ? 0.0
                                 : std::min(run.frontTime() + run.scene.time.outputInterval, run.endTime());
    return f;
}

std::string failureNote(const RunFailure& failure) {
    if (!failure.failed) return {};
    char time[48];
    std::snprintf(time, sizeof time, " at t = %.4g s", failure.time);
    std::string note = statusName(failure.status) + time;
    const std::size_t cause = failure.message.find("Cause: ");
    if (cause != std::string::npos) {
        const std::size_t from = cause + 7, to = failure.message.find_first_of(":.;", from);
        note += ": " + failure.message.substr(from, to == std::string::npos ? std::string::npos : to - from);
    }
    return note;
}

std::string runLabel(const Scene& scene) {
    return "n = " + std::to_string(scene.model.n) + ", " + variantName(scene.model.variant) + ", " +
           methodName(scene.solver.method);
}

Eigen::Vector4f overlayColor(int slot) {
    // apart from the current run's blue, orange, green and magenta (traces_panel.cpp)
    static const Eigen::Vector4f kPalette[RunOverlays::kColorSlots] = {
        {1.00f, 0.85f, 0.25f, 1.0f}, {0.30f, 0.90f, 0.90f, 1.0f}, {1.00f, 0.38f, 0.38f, 1.0f},
        {0.72f, 0.60f, 1.00f, 1.0f}, {0.65f, 1.00f, 0.35f, 1.0f}, {1.00f, 0.62f, 0.82f, 1.0f},
        {0.88f, 0.88f, 0.88f, 1.0f}, {0.75f, 0.55f, 0.32f, 1.0f}};
    return kPalette[static_cast<std::size_t>(slot) % RunOverlays::kColorSlots];
}

void RunOverlays::keep(ResultsView results, TraceColumns traces, bool pinned) {
    if (traces.size() < 2) return;
    if (!pinned) {
        const auto former = std::find_if(runs_.begin(), runs_.end(), [](const KeptRun& r) { return !r.pinned; });
        if (former != runs_.end()) runs_.erase(former);
    }
    if (runs_.size() >= static_cast<std::size_t>(kColorSlots)) runs_.erase(runs_.begin());
    KeptRun run;
    run.peaks = peaksOf(traces);
    run.failure = failureOf(results);
    run.label = runLabel(results.scene);
    run.pinned = pinned;
    for (int slot = 0; slot < kColorSlots; ++slot)  // the first colour no kept run has
        if (std::none_of(runs_.begin(), runs_.end(), [&](const KeptRun& r) { return r.colorSlot == slot; })) {
            run.colorSlot = slot;
            break;
        }
    run.results = std::move(results);
    run.traces = std::move(traces);
    runs_.push_back(std::move(run));
}

void RunOverlays::remove(std::size_t index) {
    if (index < runs_.size()) runs_.erase(runs_.begin() + static_cast<std::ptrdiff_t>(index));
}

std::vector<OverlayCurve> overlayCurves(const RunOverlays& overlays, std::vector<double> TraceColumns::*column) {
    std::vector<OverlayCurve> curves;
    for (const KeptRun& run : overlays.runs()) {
        if (!run.shown) continue;
        OverlayCurve c;
        c.label = run.label;
        c.t = run.traces.t.data();
        c.y = (run.traces.*column).data();
        c.count = run.traces.size();
        c.color = overlayColor(run.colorSlot);
        c.failure = run.failure.failed ? &run.failure : nullptr;
        curves.push_back(c);
    }
    return curves;
}

Scene refinedScene(const Scene& scene) {
    Scene refined = scene;
    refined.model.n = 2 * scene.model.n;
    return refined;
}

}  // namespace rfem::view
