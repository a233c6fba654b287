#include "rfem/studies/work_precision.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>

#include "rfem/analysis.hpp"
#include "rfem/studies/family_run.hpp"
#include "rfem/studies/plan.hpp"

namespace rfem::studies {
namespace {

// One task per family and n; a family stops at its first timeout.
struct FamilyTask {
    int n;
    Family family;
    size_t first;  // index of its first record
};

// Numbers the finished runs and hands them to the sink one at a time.
class ProgressCounter {
public:
    ProgressCounter(ProgressSink* sink, size_t total) : sink_(sink), total_(total) {}
    void finished(const BenchRecord& r) {
        if (!sink_) return;
        std::lock_guard<std::mutex> lock(mutex_);
        sink_->finished(r, ++done_, total_);
    }

private:
    ProgressSink* sink_;
    size_t total_, done_ = 0;
    std::mutex mutex_;
};

std::vector<int> sortedNs(std::vector<int> ns) {
    std::sort(ns.begin(), ns.end());
    ns.erase(std::unique(ns.begin(), ns.end()), ns.end());
    if (ns.empty() || ns.front() < 1) throw std::invalid_argument("work-precision study: the numbers of RFEs must be >= 1");
    return ns;
}

}  // namespace

WorkPrecisionResult runWorkPrecision(const Scene& scene, const WorkPrecisionOptions& options, Executor& executor,
                                     ProgressSink* progress) {
    if (!(options.budgetSeconds > 0.0)) throw std::invalid_argument("work-precision study: the budget must be > 0 s");
    const std::vector<std::string>& known = benchMethodNames();
    for (const std::string& m : options.methods)
        if (std::find(known.begin(), known.end(), m) == known.end())
            throw std::invalid_argument("work-precision study: unknown method '" + m + "'");
    WorkPrecisionResult result;
    result.ns = sortedNs(options.ns);
    const std::vector<int>& ns = result.ns;
    RunSpec base;
    base.scene = std::make_shared<const Scene>(scene);
    base.sceneName = options.sceneName;

    const double h = result.referenceStep = referenceStep(scene.time.outputInterval);
    std::vector<RunSpec> referenceSpecs;
    std::vector<ReferencePlan> references;
    for (int n : ns) references.push_back(planReference(base, n, h, referenceSpecs));
    const size_t convergenceIndex = referenceSpecs.size();
    referenceSpecs.push_back(convergenceRun(base, ns.back(), h));

    std::vector<FamilyTask> familyTasks;
    size_t recordCount = 0;
    for (int n : ns) {
        ModelDefinition definition = scene.model;
        definition.n = n;
        const double limit = rk4StabilityLimit(highestFrequency(Model(definition)));
        result.rk4Limits.push_back(limit);
        if (progress) {
            char line[160];
            std::snprintf(line, sizeof line, "n = %d: omega_max = %.6g rad/s, RK4 stability limit 2*sqrt(2)/omega_max = %.4g s",
                          n, 2.0 * std::sqrt(2.0) / limit, limit);
            progress->planned(line);
        }
        for (const std::string& m : options.methods)
            for (Family& f : familiesOf(m, limit)) {
                familyTasks.push_back({n, f, recordCount});
                recordCount += f.points.size();
            }
    }

    ProgressCounter counter(progress, referenceSpecs.size() + recordCount);
    std::vector<BudgetedTask> tasks;
    // biggest n first: the longest tasks start early and the workers finish together
    for (size_t k = referenceSpecs.size(); k-- > 0;)
        tasks.push_back({options.budgetSeconds, [&, k](RunBudget& budget) {
                             std::vector<RunOutcome> outcomes{runSpec(referenceSpecs[k], budget)};
                             counter.finished(outcomes[0].record);
                             return outcomes;
                         }});
    for (size_t t = familyTasks.size(); t-- > 0;)
        tasks.push_back({options.budgetSeconds, [&, t](RunBudget& budget) {
                             const FamilyTask& task = familyTasks[t];
                             return runFamily(base, task.n, task.family, options.budgetSeconds, budget,
                                              [&](const BenchRecord& r) { counter.finished(r); });
                         }});
    std::vector<std::vector<RunOutcome>> done = executor.run(tasks);

    // the outcomes back in plan order (the tasks went in reverse)
    std::vector<RunOutcome> referenceOutcomes(referenceSpecs.size()), sweep(recordCount);
    for (size_t k = 0; k < referenceSpecs.size(); ++k) referenceOutcomes[k] = std::move(done[referenceSpecs.size() - 1 - k].at(0));
    for (size_t t = 0; t < familyTasks.size(); ++t) {
        std::vector<RunOutcome>& outcomes = done[tasks.size() - 1 - t];
        for (size_t i = 0; i < familyTasks[t].family.points.size(); ++i)
            sweep[familyTasks[t].first + i] = std::move(outcomes.at(i));
    }

    for (size_t k = 0; k < referenceOutcomes.size(); ++k) {
        const BenchRecord& r = referenceOutcomes[k].record;
        if (k != convergenceIndex && r.status != BenchStatus::Ok)
            throw ReferenceRunFailed("the reference run " + r.method + " " + r.setting + " at n = " + std::to_string(r.n) +
                                     " did not succeed (" + benchStatusName(r.status) + "): " + r.message);
    }

    for (const RunOutcome& o : referenceOutcomes)
        if (o.record.status == BenchStatus::Ok) result.peakRotation = std::max(result.peakRotation, o.peakRotation);

    // references, their error estimates and the check against a second method
    result.referenceReport = referenceHeader(h);
    std::vector<TipSeries> referenceTraces;
    for (const ReferencePlan& p : references) {
        Reference ref = evaluateReference(p, referenceOutcomes, sweep);
        result.referenceReport += ref.report;
        result.floors.push_back(100 * ref.relativeError);
        referenceTraces.push_back(ref.traces);
        result.references.push_back(std::move(ref));
    }

    for (RunOutcome& o : sweep) {
        const size_t nIndex = static_cast<size_t>(std::find(ns.begin(), ns.end(), o.record.n) - ns.begin());
        measureErrors(o.record, o.traces, referenceTraces[nIndex]);
        result.records.push_back(std::move(o.record));
    }
    result.convergence = convergenceStudy(ns, referenceTraces, referenceOutcomes[convergenceIndex], h);
    return result;
}

}  // namespace rfem::studies
