#include "rfem/studies/advisor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

#include "rfem/analysis.hpp"
#include "rfem/integrators.hpp"

namespace rfem::studies {
namespace {

// the common setting of the model probes: Newton well below the errors judged
constexpr double kProbeRtol = 1e-8, kProbeAtol = 1e-10;
// the settings offered to the user: Newton a little looser (cheaper), far below 1e-3 of a peak
constexpr double kOfferedRtol = 1e-7, kOfferedAtol = 1e-9;
// the share of the tolerance the model (variant and n) may take; the rest is the integration's
constexpr double kModelShare = 0.8;
// CPU times within this factor are taken as equal (a shared machine's noise)
constexpr double kCostNoise = 1.25;
// the candidates' runs shorter than this [s CPU] are timed twice (ProbeRunner::run)
constexpr double kRetimeBelow = 0.25;
// a reduction is taken only when cheaper than the unreduced run, so its probe is cancelled past
// this multiple of that run's CPU (with kRetimeBelow as the least budget, for noise): on the 60 s
// deployment, modal with 12 modes would otherwise spend 14 s to be told it costs 480x
constexpr double kReductionBudgetFactor = 3.0;

// The fewer terms, the simpler the model (the order the advisor prefers at equal cost).
int simplicity(Variant v) {
    switch (v) {
        case Variant::Rigid: return 0;
        case Variant::StaticLinear: return 1;
        case Variant::StaticNonlinear: return 2;
        case Variant::Linear: return 3;
        case Variant::Nonlinear: return 4;
        case Variant::Exact: return 5;
    }
    return 5;
}

std::string sixDigits(double v) {
    char text[40];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}

std::string percent(double rel) {
    char text[40];
    if (std::isnan(rel)) return "n/a";
    if (rel >= 0.01)
        std::snprintf(text, sizeof text, "%.1f %%", 100 * rel);
    else if (rel >= 1e-4)
        std::snprintf(text, sizeof text, "%.2f %%", 100 * rel);
    else
        std::snprintf(text, sizeof text, "%.1e", rel);
    return text;
}

// The trace with the largest relative error among the selected (or -1).
int worstTrace(const TraceErrors& e, const std::array<bool, 4>& selected) {
    int worst = -1;
    for (int k = 0; k < 4; ++k)
        if (selected[k] && !std::isnan(e.rel[k]) && (worst < 0 || e.rel[k] > e.rel[worst])) worst = k;
    return worst;
}

std::string worstText(const TraceErrors& e, const std::array<bool, 4>& selected) {
    const int k = worstTrace(e, selected);
    if (k < 0) return "n/a";
    return percent(e.rel[k]) + " in " + kTraceNames[k];
}

struct Probe {
    RunSpec spec;
    RunOutcome outcome;
    bool ok() const { return outcome.record.status == BenchStatus::Ok; }
    // the scene refused the overrides: nothing was run
    bool refused() const { return outcome.record.status == BenchStatus::Failed && std::isnan(outcome.record.cpuSeconds); }
};

class ProbeRunner {
public:
    ProbeRunner(Executor& executor, double budget) : executor_(executor), budget_(budget) {}
    // runs every probe of `batch` (in parallel on the executor) and fills its outcome. A run
    // shorter than kRetimeBelow is run twice and keeps the lower CPU: the candidates are chosen by
    // their CPU, and a run of a few tens of ms on a shared machine (the other workers, their
    // caches) can take a quarter longer once in a while (its results are the same)
    void run(std::vector<Probe*> batch) { run(batch, budget_); }
    // the same with a lower CPU budget per run [s] (never above the user's)
    void run(std::vector<Probe*> batch, double budget) {
        std::vector<BudgetedTask> tasks;
        for (Probe* p : batch) {
            const RunSpec spec = p->spec;
            tasks.push_back({std::min(budget, budget_), [spec](RunBudget& b) {
                std::vector<RunOutcome> runs{runSpec(spec, b)};
                if (runs[0].record.status == BenchStatus::Ok && runs[0].record.cpuSeconds < kRetimeBelow)
                    runs.push_back(runSpec(spec, b));
                return runs;
            }});
        }
        std::vector<std::vector<RunOutcome>> done = executor_.run(tasks);
        for (size_t i = 0; i < batch.size(); ++i) {
            std::vector<RunOutcome>& runs = done[i];
            for (const RunOutcome& r : runs)
                if (!std::isnan(r.record.cpuSeconds)) cpu += r.record.cpuSeconds;
            batch[i]->outcome = std::move(runs.at(0));
            if (runs.size() > 1 && runs[1].record.status == BenchStatus::Ok)
                batch[i]->outcome.record.cpuSeconds = std::min(batch[i]->outcome.record.cpuSeconds, runs[1].record.cpuSeconds);
            count += static_cast<int>(runs.size());  // runs, retimings included
        }
    }
    int count = 0;
    double cpu = 0.0;

private:
    Executor& executor_;
    double budget_;
};

struct Setting {  // a method and its step or tolerances, as overrides
    std::string method;
    std::vector<std::string> overrides;
    std::string label;
};

Setting collocation(Method method, double dt, double rtol, double atol) {
    const std::string m = methodName(method);
    return {m, {"solver.method=" + m, "solver.dt=" + sixDigits(dt), "solver.rtol=" + sixDigits(rtol), "solver.atol=" + sixDigits(atol)},
            m + " dt = " + sixDigits(dt) + " s"};
}

// The fixed-step methods the settings are offered in: gauss6 (order 6, no numerical damping) and
// radau5 (order 5, L-stable, it damps the stiff modes). On the exact variant radau5 is often the
// cheaper at equal error (WII, exact, n = 24: radau5 dt 0.08 s 0.053 s of CPU, 1.5e-5 of U2's
// peak; gauss6 dt 0.04 s 0.13 s, before its stage predictor 0.17 s); which one is, the probes say.
constexpr Method kOfferedMethods[] = {Method::Gauss6, Method::Radau5};

// One model candidate: a variant at an n, on the probe setting.
struct ModelProbe {
    Variant variant;
    int n;
    Probe probe;
};

std::string modelLabel(Variant v, int n) { return variantName(v) + ", n = " + std::to_string(n); }

RunSpec specOf(const std::shared_ptr<const Scene>& scene, const std::string& name, Variant v, int n,
               const Setting& setting, const std::vector<std::string>& extra = {}) {
    RunSpec s;
    s.scene = scene, s.sceneName = name, s.n = n;
    s.overrides = {"model.variant=" + variantName(v)};
    s.overrides.insert(s.overrides.end(), setting.overrides.begin(), setting.overrides.end());
    s.overrides.insert(s.overrides.end(), extra.begin(), extra.end());
    s.method = setting.method, s.family = modelLabel(v, n), s.setting = setting.label;
    return s;
}

// The first natural period's share that gauss6 steps by (analysis.hpp's proposal).
double proposedCollocationStep(const Scene& scene) {
    const LinkFrequencies f = linkFrequencies(Model(scene.model));
    double dt = f.lowest > 0.0 ? 2.0 * M_PI / f.lowest / kCollocationStepsPerPeriod : kCollocationFallbackStep;
    dt = std::min(dt, scene.time.end / 8.0);
    // a whole number of output intervals, so that the steps meet the outputs
    const double k = std::max(1.0, std::floor(dt / scene.time.outputInterval));
    return k * scene.time.outputInterval;
}

struct Candidate {  // a model and setting, run, with its budget
    BudgetRow row;
    Variant variant = Variant::Nonlinear;
    int n = 0;
    Setting setting;
    std::vector<std::string> extra;  // reductions
    double peakRotation = 0.0;
    const TipSeries* traces = nullptr;  // its run's, unreduced: what a reduction of it is measured against
    std::string integrationFrom;        // how its integration error was estimated (the reasoning's words)
};

double reductionBudget(double unreducedCpu) {
    return std::max(kRetimeBelow, kReductionBudgetFactor * unreducedCpu);
}

// The small-angle variants are nested: each computes a subset of the terms of the next in
// simplicity() (linear is nonlinear without Ω, the static ones drop B, C and F too), so at the same
// n and setting a simpler one costs no more than a richer one. The cost a candidate is ranked by
// is its CPU or, where lower, that of a richer small-angle candidate of the same n and setting:
// a shared machine's noise (seen: a 60 s deployment's linear run timed 30 % above nonlinear's
// under ctest -j2) cannot then rank the richer model below the simpler one. The CPU printed stays
// the measured one. The exact variant's equations are others, so its cost is its own.
std::vector<double> rankingCosts(const std::vector<Candidate>& candidates) {
    std::vector<double> cost;
    for (const Candidate& c : candidates) {
        double least = c.row.cpuSeconds;
        if (c.variant != Variant::Exact)
            for (const Candidate& richer : candidates)
                if (richer.variant != Variant::Exact && simplicity(richer.variant) > simplicity(c.variant) && richer.n == c.n &&
                    richer.setting.label == c.setting.label && richer.extra == c.extra)
                    least = std::min(least, richer.row.cpuSeconds);
        cost.push_back(least);
    }
    return cost;
}

}  // namespace

Advice advise(const Scene& sceneIn, const AdviseOptions& o, Executor& executor) {
    if (!(o.tolerance > 0.0 && o.tolerance < 1.0)) throw std::invalid_argument("--tol: must be in (0, 1)");
    if (!(o.budgetSeconds > 0.0)) throw std::invalid_argument("--budget: must be > 0 seconds");
    if (std::none_of(o.traces.begin(), o.traces.end(), [](bool b) { return b; }))
        throw std::invalid_argument("--traces: choose at least one of U2, U3, theta, U");
    if (sceneIn.model.n < 1 || sceneIn.model.variant == Variant::Rigid)
        throw std::invalid_argument(o.sceneName + ": a rigid link (n = 0 or variant rigid) has no model error to budget");
    const auto scene = std::make_shared<const Scene>(sceneIn);
    const std::string& name = o.sceneName;
    const int n0 = scene->model.n;
    Advice advice;
    ProbeRunner runner(executor, o.budgetSeconds);

    // --- phase 1: the scene as given and refined; the variants over n on the probe setting
    Probe given{{scene, name, {}, 0, methodName(scene->solver.method), "given", "as given", true}, {}};
    Probe givenRefined = given;
    int order = methodOrder(scene->solver.method);
    if (scene->solver.method == Method::Dopri5 && scene->solver.fixedStep) order = 5;
    if (order > 0) {
        givenRefined.spec.overrides = {"solver.dt=" + sixDigits(scene->solver.dt / 2)};
    } else {
        givenRefined.spec.overrides = {"solver.rtol=" + sixDigits(std::max(scene->solver.rtol / 100, 1e-13)),
                                       "solver.atol=" + sixDigits(std::max(scene->solver.atol / 100, 1e-15))};
    }
    const double dtProbe = proposedCollocationStep(*scene) / 2;
    const Setting probeSetting = collocation(Method::Gauss6, dtProbe, kProbeRtol, kProbeAtol);
    std::vector<int> ladder;
    if (n0 % 2 == 0 && n0 / 2 >= 2) ladder.push_back(n0 / 2);
    for (int m : {n0, 2 * n0, 4 * n0}) ladder.push_back(m);
    std::vector<Variant> variants{Variant::Linear, Variant::Nonlinear, Variant::Exact};
    if (std::find(variants.begin(), variants.end(), scene->model.variant) == variants.end())
        variants.insert(variants.begin(), scene->model.variant);
    std::vector<ModelProbe> models;
    for (Variant v : variants)
        for (int m : ladder) models.push_back({v, m, {specOf(scene, name, v, m, probeSetting), {}}});
    {
        std::vector<Probe*> batch{&given, &givenRefined};
        for (ModelProbe& mp : models) batch.push_back(&mp.probe);
        // the largest first, so that the workers finish together
        std::stable_sort(batch.begin() + 2, batch.end(), [](const Probe* a, const Probe* b) {
            const bool ea = a->spec.overrides[0] == "model.variant=exact", eb = b->spec.overrides[0] == "model.variant=exact";
            return ea != eb ? ea : a->spec.n > b->spec.n;
        });
        runner.run(batch);
    }
    auto modelProbe = [&](Variant v, int m) -> const ModelProbe* {
        for (const ModelProbe& mp : models)
            if (mp.variant == v && mp.n == m && mp.probe.ok()) return &mp;
        return nullptr;
    };

    // --- the truth: exact over n, extrapolated with the orders observed
    std::vector<const ModelProbe*> exactRuns;
    for (int m : ladder)
        if (const ModelProbe* mp = modelProbe(Variant::Exact, m)) exactRuns.push_back(mp);
    if (exactRuns.size() < 2) {
        // why, in the first failed run's own words; a larger budget helps only runs it cut short
        std::string why;
        bool cutShort = false;
        for (const ModelProbe& mp : models)
            if (mp.variant == Variant::Exact && !mp.probe.ok()) {
                cutShort = cutShort || mp.probe.outcome.record.status == BenchStatus::Timeout;
                if (why.empty())
                    why = "; " + modelLabel(Variant::Exact, mp.n) + ", " + probeSetting.label + ": " + mp.probe.outcome.record.message;
            }
        throw std::runtime_error("the exact variant's runs over n failed (" + std::to_string(exactRuns.size()) + " of " +
                                 std::to_string(ladder.size()) + " succeeded): no truth to measure against" + why +
                                 (cutShort ? "; try a larger --budget" : ""));
    }
    // Richardson over n, 2n, 4n (the finest such runs that succeeded: the observed orders assume
    // the doubling), else over the two finest runs with order 2 (a failed run between them:
    // n and 4n, the factor 1/15 instead of 1/3)
    const ModelProbe *coarse = nullptr, *mid = nullptr, *fine = nullptr;
    for (int m : ladder)
        if (modelProbe(Variant::Exact, m) && modelProbe(Variant::Exact, 2 * m) && modelProbe(Variant::Exact, 4 * m))
            coarse = modelProbe(Variant::Exact, m), mid = modelProbe(Variant::Exact, 2 * m), fine = modelProbe(Variant::Exact, 4 * m);
    if (!fine) coarse = exactRuns[exactRuns.size() - 2], mid = exactRuns.back();
    TipSeries truth;
    char text[400];
    if (fine) {
        const Extrapolation x =
            extrapolateInN(coarse->probe.outcome.traces, mid->probe.outcome.traces, fine->probe.outcome.traces);
        truth = x.limit;
        std::snprintf(text, sizeof text,
                      "truth: exact at n = %d, %d, %d (%s), Richardson with the observed orders U2 %.2f, U3 %.2f, "
                      "theta %.2f, U %.2f",
                      coarse->n, mid->n, fine->n, probeSetting.label.c_str(), x.order[0], x.order[1], x.order[2], x.order[3]);
        advice.truthNote = text;
        if (!x.note.empty()) advice.truthNote += "; " + x.note;
    } else {
        const double ratio = static_cast<double>(mid->n) / coarse->n;
        truth = seriesSum(mid->probe.outcome.traces, seriesDifference(mid->probe.outcome.traces, coarse->probe.outcome.traces,
                                                                      1.0 / (ratio * ratio - 1.0)));
        std::snprintf(text, sizeof text,
                      "truth: exact at n = %d, %d only (the others failed or ran out of budget), order 2 assumed: not checked",
                      coarse->n, mid->n);
        advice.truthNote = text;
    }
    const std::array<double, 4> peaks = tracePeaks(truth);

    auto modelCauses = [&](Variant v, int m, BudgetRow& row) {
        const ModelProbe* self = modelProbe(v, m);
        const ModelProbe* exact = modelProbe(Variant::Exact, m);
        if (exact) row.discretisation = errorsOf(seriesDifference(exact->probe.outcome.traces, truth), peaks);
        if (self && exact) row.variant = errorsOf(seriesDifference(self->probe.outcome.traces, exact->probe.outcome.traces), peaks);
    };

    // --- the scene as given
    advice.given.label = modelLabel(scene->model.variant, n0) + ", " + methodName(scene->solver.method) +
                         (order > 0 ? " dt = " + sixDigits(scene->solver.dt) + " s"
                                    : " rtol = " + sixDigits(scene->solver.rtol));
    if (given.ok()) {
        advice.given.cpuSeconds = given.outcome.record.cpuSeconds;
        advice.given.total = errorsOf(seriesDifference(given.outcome.traces, truth), peaks);
        if (givenRefined.ok())
            advice.given.integration =
                errorsOf(integrationErrorSeries(given.outcome.traces, givenRefined.outcome.traces, order), peaks);
    }
    modelCauses(scene->model.variant, n0, advice.given);

    // --- phase 2: the model candidates within the model's share, cheapest first, on offered settings
    std::vector<const ModelProbe*> withinModel;
    {
        std::snprintf(text, sizeof text, "  %-20s", "model");
        std::string header = text;
        for (int k = 0; k < 4; ++k)
            if (o.traces[k]) {
                std::snprintf(text, sizeof text, " %9s", kTraceNames[k]);
                header += text;
            }
        advice.modelTable.push_back(header + "   CPU [s]  (" + probeSetting.label + ")");
    }
    for (const ModelProbe& mp : models) {
        std::snprintf(text, sizeof text, "  %-20s", modelLabel(mp.variant, mp.n).c_str());
        std::string line = text;
        if (!mp.probe.ok()) {
            advice.modelTable.push_back(line + " " + benchStatusName(mp.probe.outcome.record.status) + ": " +
                                        mp.probe.outcome.record.message.substr(0, 80));
            continue;
        }
        const TraceErrors e = errorsOf(seriesDifference(mp.probe.outcome.traces, truth), peaks);
        for (int k = 0; k < 4; ++k)
            if (o.traces[k]) {
                std::snprintf(text, sizeof text, " %9s", std::isnan(e.rel[k]) ? "stays 0" : percent(e.rel[k]).c_str());
                line += text;
            }
        std::snprintf(text, sizeof text, "  %8.3g", mp.probe.outcome.record.cpuSeconds);
        advice.modelTable.push_back(line + text);
        if (e.worst(o.traces) <= kModelShare * o.tolerance) withinModel.push_back(&mp);
    }
    std::sort(withinModel.begin(), withinModel.end(), [](const ModelProbe* a, const ModelProbe* b) {
        return a->probe.outcome.record.cpuSeconds < b->probe.outcome.record.cpuSeconds;
    });
    if (withinModel.size() > 3) withinModel.resize(3);
    const double proposed = 2 * dtProbe;
    std::vector<double> steps;
    for (double f : {1.0, 2.0, 4.0})
        if (f == 1.0 || f * proposed <= scene->time.end / 8.0) steps.push_back(f * proposed);
    struct SettingRun {
        const ModelProbe* model;
        Method method;
        double dt;
        Probe probe;
    };
    std::vector<SettingRun> settingRuns;
    for (const ModelProbe* mp : withinModel)
        for (Method method : kOfferedMethods)
            for (double dt : steps)
                settingRuns.push_back({mp, method, dt,
                                       {specOf(scene, name, mp->variant, mp->n, collocation(method, dt, kOfferedRtol, kOfferedAtol)), {}}});
    {
        std::vector<Probe*> batch;
        for (SettingRun& s : settingRuns) batch.push_back(&s.probe);
        runner.run(batch);
    }

    std::vector<Candidate> candidates;
    if (given.ok()) {
        Candidate c;
        c.row = advice.given, c.variant = scene->model.variant, c.n = n0, c.peakRotation = given.outcome.peakRotation;
        c.setting.label = "as given";
        c.traces = &given.outcome.traces;
        candidates.push_back(c);
    }
    for (size_t i = 0; i < settingRuns.size(); ++i) {
        const SettingRun& s = settingRuns[i];
        if (!s.probe.ok()) continue;
        // its refinement: the next smaller step of the same model and method, or the model's probe
        // (gauss6 at half the proposed step, Newton tighter; for radau5 at the proposed step the
        // estimate then holds radau5's error and the probe's, far smaller at order 6 and h/2)
        const TipSeries* refined = &s.model->probe.outcome.traces;
        for (const SettingRun& r : settingRuns)
            if (r.model == s.model && r.method == s.method && std::abs(r.dt - s.dt / 2) < 1e-9 * s.dt && r.probe.ok())
                refined = &r.probe.outcome.traces;
        const bool refinedIsProbe = refined == &s.model->probe.outcome.traces;
        if (refinedIsProbe && std::abs(dtProbe - s.dt / 2) > 1e-9 * s.dt) continue;  // no h/2 run: unjudged
        Candidate c;
        c.variant = s.model->variant, c.n = s.model->n;
        c.setting = collocation(s.method, s.dt, kOfferedRtol, kOfferedAtol);
        c.row.label = modelLabel(c.variant, c.n) + ", " + c.setting.label;
        c.row.cpuSeconds = s.probe.outcome.record.cpuSeconds;
        c.row.total = errorsOf(seriesDifference(s.probe.outcome.traces, truth), peaks);
        c.row.integration = errorsOf(integrationErrorSeries(s.probe.outcome.traces, *refined, methodOrder(s.method)), peaks);
        c.integrationFrom = std::string("from dt and ") + (refinedIsProbe && s.method != Method::Gauss6 ? "gauss6 at " : "") +
                            "dt/2, order " + std::to_string(methodOrder(s.method));
        modelCauses(c.variant, c.n, c.row);
        c.peakRotation = s.model->probe.outcome.peakRotation;
        c.traces = &s.probe.outcome.traces;
        candidates.push_back(c);
    }
    auto meets = [&](const Candidate& c) {
        const double total = c.row.total.worst(o.traces), integration = c.row.integration.worst(o.traces);
        return !std::isnan(total) && total <= o.tolerance && !std::isnan(integration) && integration <= 0.5 * o.tolerance;
    };
    // the cheapest; of those within kCostNoise of it (timing noise on a shared machine), the
    // simplest model: no more model than the scene needs
    const std::vector<double> cost = rankingCosts(candidates);
    const Candidate* best = nullptr;
    double cheapest = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < candidates.size(); ++i)
        if (meets(candidates[i])) cheapest = std::min(cheapest, cost[i]);
    for (size_t i = 0; i < candidates.size(); ++i) {
        const Candidate& c = candidates[i];
        if (!meets(c) || cost[i] > kCostNoise * cheapest) continue;
        if (!best || simplicity(c.variant) < simplicity(best->variant) ||
            (simplicity(c.variant) == simplicity(best->variant) && cost[i] < cost[best - candidates.data()]))
            best = &c;
    }

    // --- phase 3: the reductions of the best, through the scene's own keys (refused: not applicable)
    std::vector<std::string> reductionLines;
    Candidate chosen;
    if (best) {
        chosen = *best;
        const bool asGiven = chosen.setting.method.empty();
        const Setting base = asGiven ? Setting{methodName(scene->solver.method), {}, "as given"} : chosen.setting;
        struct Reduction {
            std::string what;
            Setting setting;
            std::vector<std::string> extra;
            Probe probe;
        };
        std::vector<Reduction> reductions;
        const double reductionCpu = reductionBudget(chosen.row.cpuSeconds);  // each reduction probe's budget [s]
        auto spec = [&](const Setting& s, const std::vector<std::string>& extra) {
            RunSpec r = specOf(scene, name, chosen.variant, chosen.n, s, extra);
            if (asGiven && s.overrides.empty()) r.method = methodName(scene->solver.method);
            return r;
        };
        reductions.push_back({"planar coordinates", base, {"model.coordinates=planar"}, {spec(base, {"model.coordinates=planar"}), {}}});
        if (chosen.variant != Variant::Exact)  // modal projects on the small-deflection modes
            for (int modes : {6, 12}) {
                const Setting modal{"modal",
                                    {"solver.method=modal", "solver.modes=" + std::to_string(modes),
                                     "solver.rtol=" + sixDigits(kOfferedRtol), "solver.atol=" + sixDigits(kOfferedAtol)},
                                    "modal " + std::to_string(modes) + " modes"};
                reductions.push_back({"modal, " + std::to_string(modes) + " modes", modal, {}, {spec(modal, {}), {}}});
            }
        {
            std::vector<Probe*> batch;
            for (Reduction& r : reductions) batch.push_back(&r.probe);
            runner.run(batch, reductionCpu);
        }
        const ModelProbe* unreduced = modelProbe(chosen.variant, chosen.n);
        for (Reduction& r : reductions) {
            if (r.probe.refused()) {
                std::string why = r.probe.outcome.record.message;
                if (why.size() > 160) why = why.substr(0, 157) + "...";
                reductionLines.push_back(r.what + ": not applicable (" + why + ")");
                continue;
            }
            if (r.probe.outcome.record.status == BenchStatus::Timeout) {
                char line[200];
                std::snprintf(line, sizeof line, "%s: not taken, cancelled after %.3g s CPU (the unreduced run takes %.3g s)",
                              r.what.c_str(), reductionCpu, chosen.row.cpuSeconds);
                reductionLines.push_back(line);
                continue;
            }
            if (!r.probe.ok()) {
                reductionLines.push_back(r.what + ": not used (" + benchStatusName(r.probe.outcome.record.status) + ": " +
                                         r.probe.outcome.record.message + ")");
                continue;
            }
            Candidate c = chosen;
            c.setting = r.setting, c.extra = r.extra;
            c.row.label = chosen.row.label + ", " + r.what;
            if (r.setting.method == "modal") c.row.label = modelLabel(c.variant, c.n) + ", " + r.setting.label;
            c.row.cpuSeconds = r.probe.outcome.record.cpuSeconds;
            c.row.total = errorsOf(seriesDifference(r.probe.outcome.traces, truth), peaks);
            c.row.hasReduction = true;
            // against the unreduced run of the same setting (the model probe's step would add the
            // setting's integration error to the reduction's); modal: its own method is the reduction
            const TipSeries* against = chosen.traces && r.setting.method != "modal" ? chosen.traces
                                       : unreduced                            ? &unreduced->probe.outcome.traces
                                                                              : nullptr;
            if (against) c.row.reduction = errorsOf(seriesDifference(r.probe.outcome.traces, *against), peaks);
            if (r.setting.method == "modal") c.row.integration = TraceErrors{};  // adaptive: inside the reduction's
            const bool ok = !std::isnan(c.row.total.worst(o.traces)) && c.row.total.worst(o.traces) <= o.tolerance;
            char line[300];
            std::snprintf(line, sizeof line, "%s: %s, %.3g s CPU against %.3g s, reduction error %s, total %s", r.what.c_str(),
                          ok && c.row.cpuSeconds < chosen.row.cpuSeconds ? "taken" : "not taken",
                          c.row.cpuSeconds, chosen.row.cpuSeconds, worstText(c.row.reduction, o.traces).c_str(),
                          worstText(c.row.total, o.traces).c_str());
            reductionLines.push_back(line);
            if (ok && c.row.cpuSeconds < chosen.row.cpuSeconds) chosen = c;
        }
        advice.meetsTolerance = true;
    } else {
        // nothing in reach: the closest, also among the models on the probe setting, and what dominates it
        for (const ModelProbe& mp : models) {
            if (!mp.probe.ok()) continue;
            Candidate c;
            c.variant = mp.variant, c.n = mp.n, c.setting = probeSetting;
            c.row.label = modelLabel(c.variant, c.n) + ", " + probeSetting.label;
            c.row.cpuSeconds = mp.probe.outcome.record.cpuSeconds;
            c.row.total = errorsOf(seriesDifference(mp.probe.outcome.traces, truth), peaks);
            modelCauses(c.variant, c.n, c.row);
            c.peakRotation = mp.probe.outcome.peakRotation;
            candidates.push_back(c);
        }
        for (const Candidate& c : candidates)
            if (!std::isnan(c.row.total.worst(o.traces)) &&
                (!best || c.row.total.worst(o.traces) < best->row.total.worst(o.traces)))
                best = &c;
        if (!best) {  // nothing ran that could be judged: no recommendation, no change
            advice.recommended.label = "none";
            advice.reasoning.push_back("no model in reach meets " + percent(o.tolerance) +
                                       ": neither the scene as given nor any model within " +
                                       percent(kModelShare * o.tolerance) + " on the probe setting ran to the end");
            advice.probes = runner.count;
            advice.probeCpuSeconds = runner.cpu;
            return advice;
        }
        chosen = *best;
    }
    advice.recommended = chosen.row;
    advice.variant = chosen.variant, advice.n = chosen.n;

    // --- the keys to change, and why
    const bool asGiven = chosen.setting.method.empty();
    auto change = [&](const std::string& key, const std::string& overrideValue, const std::string& tomlValue,
                      const std::string& why) {
        advice.overrides.push_back(key + "=" + overrideValue);
        advice.edits.push_back({key, tomlValue, why});
    };
    // the element rotations are measured on small-angle runs only (exact runs keep no states):
    // for an exact scene, on the nonlinear probe at its n
    const bool givenExact = scene->model.variant == Variant::Exact;
    const ModelProbe* rotationsOf = modelProbe(givenExact ? Variant::Nonlinear : scene->model.variant, n0);
    const double peakRotation = rotationsOf ? rotationsOf->probe.outcome.peakRotation : chosen.peakRotation;
    {  // the variant
        const TraceErrors& var = advice.given.variant;
        const std::string from = variantName(scene->model.variant), to = variantName(chosen.variant);
        std::snprintf(text, sizeof text, "peak element rotation %.2f rad", peakRotation);
        std::string line;
        if (chosen.variant != scene->model.variant) {
            line = from + " -> " + to + ": " + text + "; ";
            if (scene->model.variant == Variant::Exact) {
                line += "the small-angle model is within " + worstText(chosen.row.variant, o.traces) + " of exact";
            } else {
                line += "the " + from + " model is off by " + worstText(var, o.traces);
                if (modelProbe(scene->model.variant, n0) == nullptr) line += " (its run failed: unstable or diverged)";
                if (chosen.variant == Variant::Exact && o.traces[3] && !std::isnan(var.rel[3]) && var.rel[3] > 0.5)
                    line += " and cannot shorten (U)";
            }
            change("model.variant", to, "\"" + to + "\"", line);
        } else if (chosen.variant == Variant::Exact) {
            // the truth's own variant: how far the small-angle model is, where it runs
            BudgetRow nonlinear;
            modelCauses(Variant::Nonlinear, n0, nonlinear);
            if (modelProbe(Variant::Nonlinear, n0) && modelProbe(Variant::Exact, n0))
                line = "exact kept: " + std::string(text) + " (nonlinear, n = " + std::to_string(n0) +
                       "); the nonlinear model is off by " + worstText(nonlinear.variant, o.traces);
            else
                line = "exact kept: the small-angle models do not run here (unstable or failed)";
        } else {
            line = to + " kept: " + text + "; against exact " + worstText(chosen.row.variant, o.traces);
        }
        if (scene->model.variant == Variant::Linear || chosen.variant == Variant::Linear) {
            const ModelProbe *lin = modelProbe(Variant::Linear, chosen.n), *nl = modelProbe(Variant::Nonlinear, chosen.n);
            if (lin && nl)
                line += "; linear against nonlinear " +
                        worstText(errorsOf(seriesDifference(lin->probe.outcome.traces, nl->probe.outcome.traces), peaks), o.traces);
            else if (!lin)
                line += "; linear does not run here (" + std::string("unstable or failed") + ")";
        }
        advice.reasoning.push_back(line);
    }
    {  // n
        const ModelProbe *self = modelProbe(chosen.variant, chosen.n), *finer = modelProbe(chosen.variant, 2 * chosen.n);
        std::string line = "n = " + std::to_string(chosen.n);
        if (self && finer) {
            const TraceErrors moved = errorsOf(seriesDifference(finer->probe.outcome.traces, self->probe.outcome.traces), peaks);
            line += (chosen.n == n0 ? " kept: " : chosen.n < n0 ? " suffices: " : " needed: ") + std::string("n = ") +
                    std::to_string(2 * chosen.n) + " moves " + worstText(moved, o.traces);
        } else {
            line += " needed: its discretisation error is " + worstText(chosen.row.discretisation, o.traces) +
                    (fine ? " (Richardson, observed order)" : " (Richardson, order 2 assumed)");
        }
        if (chosen.n != n0) {
            line += "; at n = " + std::to_string(n0) + " it is " + worstText(advice.given.discretisation, o.traces);
            if (const ModelProbe* half = modelProbe(Variant::Exact, chosen.n / 2); half && chosen.n / 2 != n0)
                line += ", at n = " + std::to_string(chosen.n / 2) + " " +
                        worstText(errorsOf(seriesDifference(half->probe.outcome.traces, truth), peaks), o.traces);
            change("beam.n", std::to_string(chosen.n), std::to_string(chosen.n), line);
        }
        advice.reasoning.push_back(line);
    }
    {  // method and step
        std::string line;
        if (asGiven) {
            line = methodName(scene->solver.method) + " as given: integration error " +
                   worstText(chosen.row.integration, o.traces) + " of peak";
        } else if (chosen.setting.method == "modal") {
            line = chosen.setting.label + ": reduction error " + worstText(chosen.row.reduction, o.traces);
        } else if (std::isnan(chosen.row.integration.worst(o.traces))) {
            line = chosen.setting.label + ": the probes' setting (1/60 of the first period), integration error not estimated";
        } else {
            line = chosen.setting.label + ": integration error " + worstText(chosen.row.integration, o.traces) + " of peak (" +
                   chosen.integrationFrom + ")";
        }
        if (!asGiven) {
            for (const std::string& ov : chosen.setting.overrides) {
                const size_t eq = ov.find('=');
                const std::string key = ov.substr(0, eq), value = ov.substr(eq + 1);
                bool same = false;
                if (key == "solver.method") same = value == methodName(scene->solver.method);
                if (key == "solver.dt") same = std::abs(std::stod(value) - scene->solver.dt) <= 1e-12 * scene->solver.dt;
                if (key == "solver.rtol") same = std::abs(std::stod(value) - scene->solver.rtol) <= 1e-12 * scene->solver.rtol;
                if (key == "solver.atol") same = std::abs(std::stod(value) - scene->solver.atol) <= 1e-12 * scene->solver.atol;
                if (key == "solver.modes") same = scene->solver.method == Method::Modal && std::stoi(value) == scene->solver.modes;
                if (!same) change(key, value, key == "solver.method" ? "\"" + value + "\"" : value, line);
            }
        }
        advice.reasoning.push_back(line);
    }
    for (const std::string& ov : chosen.extra) {
        const size_t eq = ov.find('=');
        change(ov.substr(0, eq), ov.substr(eq + 1), "\"" + ov.substr(eq + 1) + "\"", "the reduction holds here: " +
               worstText(chosen.row.reduction, o.traces) + " from the full model");
    }
    for (const std::string& l : reductionLines) advice.reasoning.push_back(l);
    if (!advice.meetsTolerance) {
        std::string line = "no model in reach meets " + percent(o.tolerance);
        if (best) {
            const TraceErrors* causes[] = {&chosen.row.integration, &chosen.row.discretisation, &chosen.row.variant};
            const char* names[] = {"integration", "discretisation in n", "variant"};
            auto size = [&](int c) {  // unknown counts as none
                const double w = causes[c]->worst(o.traces);
                return std::isnan(w) ? -1.0 : w;
            };
            int dominant = 0;
            for (int c = 1; c < 3; ++c)
                if (size(c) > size(dominant)) dominant = c;
            line += ": the closest, " + chosen.row.label + ", is off by " + worstText(chosen.row.total, o.traces) + " (" +
                    names[dominant] + " dominates); a tolerance of " + percent(1.05 * chosen.row.total.worst(o.traces)) +
                    " would cost " + sixDigits(chosen.row.cpuSeconds) + " s of CPU a run";
        }
        advice.reasoning.push_back(line);
    }
    advice.probes = runner.count;
    advice.probeCpuSeconds = runner.cpu;
    return advice;
}

std::string budgetTable(const BudgetRow& row, const std::array<bool, 4>& traces) {
    std::string out;
    char line[400];
    std::snprintf(line, sizeof line, "  %-16s", "cause");
    out += line;
    for (int k = 0; k < 4; ++k)
        if (traces[k]) {
            std::snprintf(line, sizeof line, " %21s", (std::string(kTraceNames[k]) + " [" + kTraceUnits[k] + "]").c_str());
            out += line;
        }
    out += "\n";
    auto cell = [](const TraceErrors& e, int k) {
        char c[64];
        if (std::isnan(e.abs[k]))
            std::snprintf(c, sizeof c, "%21s", "-");
        else if (std::isnan(e.rel[k]))
            std::snprintf(c, sizeof c, "%10s (%8.1e)", "stays 0", e.abs[k]);
        else
            std::snprintf(c, sizeof c, "%10s (%8.1e)", percent(e.rel[k]).c_str(), e.abs[k]);
        return std::string(" ") + c;
    };
    const std::pair<const char*, const TraceErrors*> rows[] = {{"integration", &row.integration},
                                                               {"discretisation", &row.discretisation},
                                                               {"variant", &row.variant},
                                                               {"reduction", &row.reduction},
                                                               {"predicted total", &row.total}};
    for (const auto& [label, errors] : rows) {
        if (errors == &row.reduction && !row.hasReduction) continue;
        std::snprintf(line, sizeof line, "  %-16s", label);
        out += line;
        for (int k = 0; k < 4; ++k)
            if (traces[k]) out += cell(*errors, k);
        out += "\n";
    }
    return out;
}

}  // namespace rfem::studies
