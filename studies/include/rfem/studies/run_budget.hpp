// What a task sees of the executor running it: the cancel flag of each run it starts, raised
// when the run has spent its CPU budget.
#pragma once

#include <atomic>

namespace rfem::studies {

class RunBudget {
public:
    virtual ~RunBudget() = default;
    /// Arms the budget for a run starting now (budgeted = false: it never cancels) and returns
    /// the flag to pass as RunControl::cancel. Call finish() after the run.
    virtual const std::atomic<bool>* start(bool budgeted) = 0;
    virtual void finish() = 0;
};

}  // namespace rfem::studies
