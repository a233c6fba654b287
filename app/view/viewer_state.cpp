#include "view/viewer_state.hpp"

#include <cmath>

#include "rfem/preflight.hpp"

namespace rfem::view {

void ViewerState::submitEditedScene() {
    for (std::size_t j = 0; j < editedScene.model.base.joints.size(); ++j) {
        const std::string problem = validateProfile(editedScene.model.base.joints[j].profile);
        if (!problem.empty()) {
            editError = "joint " + std::to_string(j + 1) + ": " + problem;
            return;
        }
    }
    editError.clear();
    largeRunWarning.clear();
    // the viewer keeps every sample with its coordinates (6n doubles)
    PreflightRequest request;
    request.bytesPerKeptSample = static_cast<double>(sizeof(ViewSample) + 32) + 48.0 * editedScene.model.n;
    const PreflightReport report = preflight(editedScene.model, editedScene.solver, editedScene.time, request);
    runEstimate = describeEstimate(report.estimate, editedScene.solver);
    if (!report.refusals.empty()) {
        editError = report.refusals.front().key + ": " + report.refusals.front().message;
        return;
    }
    for (const PreflightFinding& w : report.warnings) largeRunWarning += (largeRunWarning.empty() ? "" : "; ") + w.key + ": " + w.message;
    if (!largeRunWarning.empty()) return;  // asks first (model panel)
    handoff->submit(editedScene);
}

void ViewerState::confirmLargeRun() {
    if (largeRunWarning.empty()) return;
    largeRunWarning.clear();
    handoff->submit(editedScene);
}

void ViewerState::submitRefinedRun() {
    if (editedScene.model.n < 1) return;  // a rigid link has no n to refine
    editedScene = refinedScene(editedScene);
    keepCurrentRun = true;
    submitEditedScene();
    if (!editError.empty()) keepCurrentRun = false;  // nothing replaces the current run
}

void ViewerState::pullResults() {
    const std::uint64_t before = results.generation;
    ResultsView incoming = results;  // cheap: shared pointers
    handoff->copyNewResults(incoming);
    if (incoming.generation != before) {
        // keep the finished (or cancelled) run to compare
        overlays.keep(std::move(results), std::move(traces), keepCurrentRun);
        keepCurrentRun = false;
        traces.clear();
        peakRotation = 0.0;
        peakTipDisplacement = 0.0;
    }
    for (std::size_t k = traces.size(); k < incoming.samples.size(); ++k) {
        traces.append(*incoming.samples[k]);
        peakRotation = std::max(peakRotation, view::peakRotation({incoming.samples[k]}));
        const TipDisplacement& tip = incoming.samples[k]->tip;
        peakTipDisplacement = std::max(peakTipDisplacement, std::hypot(tip.U2, tip.U3, tip.U));
    }
    results = std::move(incoming);
    if (autoMagnify && results.model) {  // the rule of `rfem snapshot --magnify auto`
        const double limit = 0.1 * results.model->division().length;
        magnify = peakTipDisplacement * 10.0 <= limit ? 10.0 : std::max(1.0, limit / peakTipDisplacement);
    }
}

}  // namespace rfem::view
