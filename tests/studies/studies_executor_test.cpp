// The thread pool executor: outcomes in the order of the tasks whatever worker ran them, each
// task's CPU budget enforced on its budgeted runs only.
#include <gtest/gtest.h>
#include <time.h>

#include <chrono>

#include "rfem/studies/thread_executor.hpp"

namespace rfem::studies {
namespace {

double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Spends CPU until the run's cancel flag rises or `cpuSeconds` are spent; the record says
// which ("cancelled" or "done") and how much CPU it took. A wall-clock limit keeps a broken
// watchdog from hanging the test.
RunOutcome spin(RunBudget& budget, bool budgeted, double cpuSeconds) {
    RunOutcome out;
    const std::atomic<bool>* cancel = budget.start(budgeted);
    const double start = threadCpuSeconds();
    const auto wallLimit = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    volatile double sink = 0.0;
    while (!cancel->load() && threadCpuSeconds() - start < cpuSeconds && std::chrono::steady_clock::now() < wallLimit)
        for (int i = 0; i < 1000; ++i) sink = sink + 1.0;
    budget.finish();
    out.record.cpuSeconds = threadCpuSeconds() - start;
    out.record.message = cancel->load() ? "cancelled" : "done";
    return out;
}

TEST(ThreadExecutor, ReturnsTheOutcomesInTheOrderOfTheTasks) {
    std::vector<BudgetedTask> tasks;
    for (int k = 0; k < 7; ++k)
        tasks.push_back({1.0, [k](RunBudget&) {
                             std::vector<RunOutcome> outcomes(static_cast<size_t>(k % 3));
                             for (RunOutcome& o : outcomes) o.record.n = k;
                             return outcomes;
                         }});
    ThreadExecutor executor(2);
    const auto outcomes = executor.run(tasks);
    ASSERT_EQ(outcomes.size(), tasks.size());
    for (int k = 0; k < 7; ++k) {
        ASSERT_EQ(outcomes[k].size(), static_cast<size_t>(k % 3));
        for (const RunOutcome& o : outcomes[k]) EXPECT_EQ(o.record.n, k);
    }
}

TEST(ThreadExecutor, CancelsABudgetedRunOnceItsCpuIsSpent) {
    ThreadExecutor executor(2);
    const auto outcomes = executor.run({
        {0.05, [](RunBudget& b) { return std::vector<RunOutcome>{spin(b, true, 10.0)}; }},
        // the same budget does not hold a run started unbudgeted (a reference)
        {0.05, [](RunBudget& b) { return std::vector<RunOutcome>{spin(b, false, 0.15)}; }},
    });
    ASSERT_EQ(outcomes.size(), 2u);
    EXPECT_EQ(outcomes[0][0].record.message, "cancelled");
    EXPECT_GE(outcomes[0][0].record.cpuSeconds, 0.05);
    EXPECT_EQ(outcomes[1][0].record.message, "done");
}

}  // namespace
}  // namespace rfem::studies
