// Runs tasks on a few worker threads; each solver run inside a task can be held to a CPU-time
// budget: a watchdog thread reads the worker's thread CPU clock and raises the run's cancel flag
// (RunControl::cancel) when the budget is spent. Thread CPU time, so parallel workers do not
// charge each other.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

namespace rfem::studies {

/// What a task sees of its worker: the cancel flag of the run it is about to start.
class RunBudget {
public:
    virtual ~RunBudget() = default;
    /// Arms the watchdog for a run starting now (budgeted = false: it never cancels) and
    /// returns the flag to pass as RunControl::cancel. Call finish() after the run.
    virtual const std::atomic<bool>* start(bool budgeted) = 0;
    virtual void finish() = 0;
};

using BudgetedTask = std::function<void(RunBudget&)>;

/// Runs every task once, at most `workers` at a time, and returns when all are done. Tasks
/// start in the order given (put the longest first). `budgetSeconds` > 0 is the CPU time of one
/// budgeted run. A task must not throw.
void runBudgeted(const std::vector<BudgetedTask>& tasks, int workers, double budgetSeconds);

}  // namespace rfem::studies
