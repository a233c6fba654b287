#include "rfem/studies/run_spec.hpp"

#include <algorithm>

#include "rfem/adequacy.hpp"

namespace rfem::studies {
namespace {

bool methodAvailable(const std::string& method) {
    const std::vector<std::string> names = methodNames();
    return std::find(names.begin(), names.end(), method) != names.end();
}

BenchStatus statusOf(RunStatus s) {
    switch (s) {
        case RunStatus::Ok: return BenchStatus::Ok;
        case RunStatus::Diverged: return BenchStatus::Unstable;
        case RunStatus::Cancelled: return BenchStatus::Timeout;
        case RunStatus::Failed:
        case RunStatus::Invalid: break;
    }
    return BenchStatus::Failed;
}

}  // namespace

RunOutcome runSpec(const RunSpec& spec, RunBudget& budget) {
    RunOutcome out;
    BenchRecord& r = out.record;
    r.method = spec.method, r.family = spec.family, r.setting = spec.setting;
    r.n = spec.n > 0 ? spec.n : spec.scene->model.n;
    if (!methodAvailable(spec.method)) {
        r.status = BenchStatus::Unavailable;
        r.message = "method not built into this rfem";
        return out;
    }
    Scene runScene;
    try {
        std::vector<std::string> overrides;
        if (spec.n > 0) overrides.push_back("beam.n=" + std::to_string(spec.n));
        overrides.insert(overrides.end(), spec.overrides.begin(), spec.overrides.end());
        // through the scene's text, so that every override is checked as `--set` checks it
        runScene = parseScene(sceneToToml(*spec.scene), spec.sceneName, overrides);
    } catch (const std::exception& e) {
        r.status = BenchStatus::Failed;
        r.message = e.what();
        return out;
    }
    const Model model(runScene.model);
    RunControl control;
    control.cancel = budget.start(spec.budgeted);
    control.keepSamples = false;  // the traces are gathered here
    control.elementRotations = warningsNeedRotations(runScene);  // for the adequacy warnings
    control.onSample = [&](const Sample& s) {
        out.traces.t.push_back(s.t);
        out.traces.tip.push_back(s.tip);
        out.peakRotation = std::max(out.peakRotation, s.elementRotation);
    };
    const RunResult result = integrate(model, runScene.solver, runScene.time, control);
    budget.finish();
    r.status = result.cause == FailureCause::ExplicitStepTooLarge ? BenchStatus::Unstable : statusOf(result.status);
    r.message = result.message;
    r.cpuSeconds = result.stats.cpuSeconds;
    r.steps = result.stats.steps;
    r.rhsEvaluations = result.stats.rhsEvaluations;
    r.jacobianEvaluations = result.stats.jacobianEvaluations;
    return out;
}

}  // namespace rfem::studies
