// The executor of one process: tasks on a few worker threads, each solver run held to its CPU
// budget by a watchdog thread that reads the worker's thread CPU clock and raises the run's
// cancel flag (RunControl::cancel) when the budget is spent. Thread CPU time, so parallel
// workers do not charge each other.
#pragma once

#include "rfem/studies/executor.hpp"

namespace rfem::studies {

class ThreadExecutor final : public Executor {
public:
    explicit ThreadExecutor(int workers) : workers_(workers < 1 ? 1 : workers) {}
    std::vector<std::vector<RunOutcome>> run(const std::vector<BudgetedTask>& tasks) override;

private:
    int workers_;
};

}  // namespace rfem::studies
