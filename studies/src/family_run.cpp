#include "rfem/studies/family_run.hpp"

#include <cstdio>

namespace rfem::studies {

std::vector<RunOutcome> runFamily(const RunSpec& base, int n, const Family& family, double budgetSeconds,
                                  RunBudget& budget, const std::function<void(const BenchRecord&)>& onRun) {
    std::vector<RunOutcome> outcomes(family.points.size());
    bool overBudget = false;
    double previousCpu = 0.0;
    for (size_t i = 0; i < family.points.size(); ++i) {
        const SweepPoint& point = family.points[i];
        RunOutcome& out = outcomes[i];
        const double predicted = previousCpu * point.costOverPrevious;
        if (overBudget || predicted > budgetSeconds) {
            out.record.method = family.method, out.record.family = family.label;
            out.record.n = n, out.record.setting = point.setting;
            out.record.status = BenchStatus::Timeout;
            char why[160];
            if (overBudget)
                std::snprintf(why, sizeof why, "not run: a cheaper setting of this family exceeded the budget");
            else
                std::snprintf(why, sizeof why, "not run: predicted %.3g s CPU from the previous setting's %.3g s",
                              predicted, previousCpu);
            out.record.message = why;
            overBudget = true;
        } else {
            RunSpec spec = base;
            spec.overrides.insert(spec.overrides.end(), point.overrides.begin(), point.overrides.end());
            spec.n = n, spec.method = family.method, spec.family = family.label, spec.setting = point.setting;
            spec.budgeted = true;
            out = runSpec(spec, budget);
            out.record.predictedUnstable = point.predictedUnstable;
            if (out.record.unstableAsPredicted()) out.record.message = "unstable, as predicted: " + out.record.message;
            overBudget = out.record.status == BenchStatus::Timeout;
            previousCpu = out.record.cpuSeconds;
        }
        if (onRun) onRun(out.record);
    }
    return outcomes;
}

}  // namespace rfem::studies
