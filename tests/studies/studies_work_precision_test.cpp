// The work-precision planner over a fake executor that runs the tasks in order on this thread:
// a record for every planned point, a family stopping at its first timeout, a setting predicted
// over the budget left out, and bad options refused before any run. A short spin-up (0.2 s at
// n = 2, rk4 and gauss6) keeps it fast.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rfem/studies/plan.hpp"
#include "rfem/studies/work_precision.hpp"
#include "test_support.hpp"

namespace rfem::studies {
namespace {

// Raises the cancel flag of the `cancelAt`-th budgeted run (1-based; 0: never) as it starts,
// as the thread pool's watchdog does once a run has spent its budget.
class FakeBudget final : public RunBudget {
public:
    explicit FakeBudget(int cancelAt) : cancelAt_(cancelAt) {}
    const std::atomic<bool>* start(bool budgeted) override {
        budgeted ? ++budgetedStarts : ++unbudgetedStarts;
        cancel = budgeted && budgetedStarts == cancelAt_;
        return &cancel;
    }
    void finish() override { ++finishes; }

    std::atomic<bool> cancel{false};
    int budgetedStarts = 0, unbudgetedStarts = 0, finishes = 0;

private:
    int cancelAt_;
};

// Runs the tasks one after another and keeps what it was given and what each task started.
class SequentialExecutor final : public Executor {
public:
    explicit SequentialExecutor(int cancelAt = 0) : cancelAt_(cancelAt) {}
    std::vector<std::vector<RunOutcome>> run(const std::vector<BudgetedTask>& tasks) override {
        std::vector<std::vector<RunOutcome>> outcomes;
        for (const BudgetedTask& task : tasks) {
            FakeBudget budget(cancelAt_);
            outcomes.push_back(task.run(budget));
            budgets.push_back(task.budgetSeconds);
            budgetedStarts.push_back(budget.budgetedStarts);
            unbudgetedStarts.push_back(budget.unbudgetedStarts);
            EXPECT_EQ(budget.finishes, budget.budgetedStarts + budget.unbudgetedStarts);
        }
        return outcomes;
    }

    std::vector<double> budgets;
    std::vector<int> budgetedStarts, unbudgetedStarts;

private:
    int cancelAt_;
};

class CountingProgress final : public ProgressSink {
public:
    void planned(const std::string& line) override { plannedLines.push_back(line); }
    void finished(const BenchRecord&, size_t done, size_t total) override {
        EXPECT_EQ(done, ++finishedRuns);
        totals.push_back(total);
    }
    std::vector<std::string> plannedLines;
    size_t finishedRuns = 0;
    std::vector<size_t> totals;
};

Scene shortSpinUp() { return loadScene(rfem::test::scenePath("spinup.toml"), {"time.end=0.2"}); }

WorkPrecisionOptions options(double budgetSeconds = 100.0) { return {{"rk4", "gauss6"}, {2}, budgetSeconds, "spinup.toml"}; }

// The plan the study should have made: rk4's 4 settings, then gauss6's 4.
std::vector<std::pair<std::string, std::string>> plannedPoints(double rk4Limit) {
    std::vector<std::pair<std::string, std::string>> points;
    for (const char* method : {"rk4", "gauss6"})
        for (const Family& f : familiesOf(method, rk4Limit))
            for (const SweepPoint& p : f.points) points.emplace_back(f.label, p.setting);
    return points;
}

TEST(WorkPrecisionStudy, ReturnsARecordForEveryPlannedPoint) {
    SequentialExecutor executor;
    CountingProgress progress;
    const WorkPrecisionResult result = runWorkPrecision(shortSpinUp(), options(), executor, &progress);

    // 3 newmark references and the dopri5 check at n = 2, the convergence run at n = 4, 2 families
    ASSERT_EQ(executor.budgets.size(), 7u);
    for (double b : executor.budgets) EXPECT_EQ(b, 100.0);
    ASSERT_EQ(result.ns, std::vector<int>{2});
    ASSERT_EQ(result.rk4Limits.size(), 1u);
    const auto planned = plannedPoints(result.rk4Limits[0]);
    ASSERT_EQ(result.records.size(), planned.size());
    for (size_t i = 0; i < planned.size(); ++i) {
        const BenchRecord& r = result.records[i];
        EXPECT_EQ(r.n, 2);
        EXPECT_EQ(r.family, planned[i].first);
        EXPECT_EQ(r.setting, planned[i].second);
        if (r.method == "gauss6" || r.setting == "dt=0.25*limit") {
            EXPECT_EQ(r.status, BenchStatus::Ok) << r.setting << ": " << r.message;
            EXPECT_GT(r.maxRelativeError(), 0.0) << r.setting;
            EXPECT_LT(r.maxRelativeError(), 1.0) << r.setting;
            EXPECT_GT(r.steps, 0) << r.setting;
        }
    }
    ASSERT_EQ(result.references.size(), 1u);
    ASSERT_EQ(result.floors.size(), 1u);
    EXPECT_GT(result.floors[0], 0.0);
    EXPECT_NE(result.referenceReport.find("reference: newmark"), std::string::npos) << result.referenceReport;
    EXPECT_EQ(result.convergence.referenceN, 4);
    ASSERT_EQ(result.convergence.points.size(), 1u);
    EXPECT_EQ(result.convergence.points[0].n, 2);
    EXPECT_TRUE(result.convergence.note.empty()) << result.convergence.note;

    ASSERT_EQ(progress.plannedLines.size(), 1u);
    EXPECT_EQ(progress.plannedLines[0].rfind("n = 2: omega_max", 0), 0u) << progress.plannedLines[0];
    EXPECT_EQ(progress.finishedRuns, 5u + planned.size());
    for (size_t total : progress.totals) EXPECT_EQ(total, 5u + planned.size());
}

TEST(WorkPrecisionStudy, AFamilyStopsAtItsFirstTimeout) {
    SequentialExecutor executor(/*cancelAt=*/2);  // the second setting of each family times out
    const WorkPrecisionResult result = runWorkPrecision(shortSpinUp(), options(), executor);

    for (size_t k = 0; k < executor.budgets.size(); ++k) {
        // references are never budgeted; a family starts its first two settings only
        const bool family = executor.unbudgetedStarts[k] == 0;
        EXPECT_EQ(executor.budgetedStarts[k], family ? 2 : 0) << "task " << k;
        if (!family) {
            EXPECT_EQ(executor.unbudgetedStarts[k], 1) << "task " << k;
        }
    }
    ASSERT_EQ(result.records.size(), 8u);
    for (size_t family = 0; family < 2; ++family) {
        const BenchRecord* r = &result.records[4 * family];
        EXPECT_NE(r[0].status, BenchStatus::Timeout) << r[0].family;
        EXPECT_EQ(r[1].status, BenchStatus::Timeout) << r[1].family;
        EXPECT_EQ(r[1].message.rfind("cancelled", 0), 0u) << r[1].message;
        for (int i = 2; i < 4; ++i) {
            EXPECT_EQ(r[i].status, BenchStatus::Timeout) << r[i].setting;
            EXPECT_EQ(r[i].message, "not run: a cheaper setting of this family exceeded the budget");
            EXPECT_EQ(r[i].steps, 0);
            EXPECT_TRUE(std::isnan(r[i].cpuSeconds));
        }
    }
}

TEST(WorkPrecisionStudy, ASettingPredictedOverTheBudgetIsNotRun) {
    SequentialExecutor executor;
    // any CPU time of the first setting predicts the second over this budget
    const WorkPrecisionResult result = runWorkPrecision(shortSpinUp(), options(1e-12), executor);
    ASSERT_EQ(result.records.size(), 8u);
    for (size_t family = 0; family < 2; ++family) {
        const BenchRecord* r = &result.records[4 * family];
        EXPECT_GT(r[0].steps, 0) << r[0].family;
        EXPECT_EQ(r[1].message.rfind("not run: predicted ", 0), 0u) << r[1].message;
        EXPECT_EQ(r[2].message, "not run: a cheaper setting of this family exceeded the budget");
    }
}

TEST(WorkPrecisionStudy, RefusesBadOptionsBeforeAnyRun) {
    SequentialExecutor executor;
    WorkPrecisionOptions unknown = options();
    unknown.methods = {"rk4", "euler"};
    EXPECT_THROW(runWorkPrecision(shortSpinUp(), unknown, executor), std::invalid_argument);
    WorkPrecisionOptions noN = options();
    noN.ns.clear();
    EXPECT_THROW(runWorkPrecision(shortSpinUp(), noN, executor), std::invalid_argument);
    EXPECT_THROW(runWorkPrecision(shortSpinUp(), options(0.0), executor), std::invalid_argument);
    EXPECT_TRUE(executor.budgets.empty());
}

}  // namespace
}  // namespace rfem::studies
