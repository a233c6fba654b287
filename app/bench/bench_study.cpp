#include "bench/bench_study.hpp"

#include <algorithm>
#include <cmath>

namespace rfem::app::bench {
namespace {

bool methodAvailable(const std::string& method) {
    const std::vector<std::string> names = methodNames();
    return std::find(names.begin(), names.end(), method) != names.end();
}

std::array<double, 4> asArray(const TipDisplacement& d) { return {d.U2, d.U3, d.theta, d.U}; }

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

RunOutcome runSpec(const Scene& scene, const std::string& sceneName, const RunSpec& spec, RunBudget& budget) {
    RunOutcome out;
    BenchRecord& r = out.record;
    r.method = spec.method, r.family = spec.family, r.n = spec.n, r.setting = spec.setting;
    if (!methodAvailable(spec.method)) {
        r.status = BenchStatus::Unavailable;
        r.message = "method not built into this rfem";
        return out;
    }
    Scene runScene;
    try {
        std::vector<std::string> overrides{"beam.n=" + std::to_string(spec.n)};
        overrides.insert(overrides.end(), spec.overrides.begin(), spec.overrides.end());
        runScene = parseScene(sceneToToml(scene), sceneName, overrides);
    } catch (const std::exception& e) {
        r.status = BenchStatus::Failed;
        r.message = e.what();
        return out;
    }
    const Model model(runScene.model);
    RunControl control;
    control.cancel = budget.start(spec.budgeted);
    control.onSample = [&](const Sample& s) {
        out.traces.t.push_back(s.t);
        out.traces.tip.push_back(s.tip);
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

TraceComparison compareTraces(const TipSeries& a, const TipSeries& reference) {
    TraceComparison c;
    std::array<double, 4> peak{};
    for (const TipDisplacement& d : reference.tip) {
        const auto v = asArray(d);
        for (int k = 0; k < 4; ++k) peak[k] = std::max(peak[k], std::abs(v[k]));
    }
    const size_t count = std::min(a.t.size(), reference.t.size());
    for (size_t i = 0; i < count; ++i) {
        if (std::abs(a.t[i] - reference.t[i]) > 1e-9 * std::max(1.0, reference.t[i])) break;
        const auto x = asArray(a.tip[i]), y = asArray(reference.tip[i]);
        for (int k = 0; k < 4; ++k) c.maxAbs[k] = std::max(c.maxAbs[k], std::abs(x[k] - y[k]));
        c.samplesCompared = i + 1;
    }
    for (int k = 0; k < 4; ++k) c.maxRel[k] = peak[k] > 0.0 ? c.maxAbs[k] / peak[k] : kNotMeasured;
    return c;
}

void measureErrors(BenchRecord& record, const TipSeries& traces, const TipSeries& reference) {
    if (record.status != BenchStatus::Ok) return;
    const TraceComparison c = compareTraces(traces, reference);
    if (c.samplesCompared == 0 || c.samplesCompared < reference.t.size()) {
        record.status = BenchStatus::Failed;
        record.message = "output times do not match the reference's";
        return;
    }
    record.maxAbsError = c.maxAbs;
    record.maxRelError = c.maxRel;
}

TipSeries richardson(const TipSeries& coarse, const TipSeries& fine) {
    TipSeries out;
    const size_t count = std::min(coarse.t.size(), fine.t.size());
    for (size_t i = 0; i < count; ++i) {
        const TipDisplacement &c = coarse.tip[i], &f = fine.tip[i];
        out.t.push_back(fine.t[i]);
        out.tip.push_back({(4 * f.U2 - c.U2) / 3, (4 * f.U3 - c.U3) / 3, (4 * f.theta - c.theta) / 3,
                           (4 * f.U - c.U) / 3});
    }
    return out;
}

}  // namespace rfem::app::bench
