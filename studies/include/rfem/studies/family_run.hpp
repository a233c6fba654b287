// The runs of one family of settings (one line of a work-precision chart) at one n, loosest
// first, held to a CPU budget: a family stops at its first timeout, and a setting whose CPU
// time, predicted from the previous one, exceeds the budget is not run.
#pragma once

#include <functional>
#include <vector>

#include "rfem/studies/plan.hpp"
#include "rfem/studies/run_spec.hpp"

namespace rfem::studies {

/// One outcome per point of `family`, on the scene of `base` at n. The settings not run are
/// "timeout" records saying why. `onRun` (optional) sees each record as it is made.
std::vector<RunOutcome> runFamily(const RunSpec& base, int n, const Family& family, double budgetSeconds,
                                  RunBudget& budget, const std::function<void(const BenchRecord&)>& onRun = {});

}  // namespace rfem::studies
