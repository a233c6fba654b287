// Where the runs of a study are made. The planners only hand an Executor a list of tasks, so
// how they are run (threads here, processes over MPI later) changes nothing in them.
#pragma once

#include <functional>
#include <vector>

#include "rfem/studies/run_budget.hpp"
#include "rfem/studies/run_spec.hpp"

namespace rfem::studies {

/// One or more solver runs made in order by one worker (e.g. a family, loosest setting first,
/// so that it can stop at its first timeout). Each run the task starts budgeted may use
/// `budgetSeconds` of CPU before its cancel flag is raised.
struct BudgetedTask {
    double budgetSeconds = 0.0;
    /// Returns its outcomes by value, not through memory shared with the planner, so that an
    /// executor may run it in another process (each building the same plan) and send them back.
    std::function<std::vector<RunOutcome>(RunBudget&)> run;
};

class Executor {
public:
    virtual ~Executor() = default;
    /// Runs every task once and returns when all are done, the outcomes of tasks[k] at [k].
    /// Tasks may run concurrently; they start in the order given (put the longest first). A task
    /// must not throw.
    virtual std::vector<std::vector<RunOutcome>> run(const std::vector<BudgetedTask>& tasks) = 0;
};

}  // namespace rfem::studies
