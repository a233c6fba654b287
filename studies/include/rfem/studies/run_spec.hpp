// One solver run of a study: the scene at n with overrides, under a CPU budget, and what came
// of it (its record and its tip traces).
#pragma once

#include <string>
#include <vector>

#include "rfem/scene.hpp"
#include "rfem/studies/run_budget.hpp"
#include "rfem/studies/record.hpp"
#include "rfem/studies/tip_series.hpp"

namespace rfem::studies {

/// One solver run to make.
struct RunSpec {
    int n = 0;
    std::string method, family, setting;
    std::vector<std::string> overrides;  ///< On top of the scene and beam.n.
    bool budgeted = true;                ///< false: references, never cancelled.
};

struct RunOutcome {
    BenchRecord record;  ///< Errors not yet measured.
    TipSeries traces;
};

/// Runs `spec` on `scene` (the user's scene with its overrides). A method not in methodNames()
/// is "unavailable" without running; overrides the scene rejects make a "failed" record.
RunOutcome runSpec(const Scene& scene, const std::string& sceneName, const RunSpec& spec, RunBudget& budget);

}  // namespace rfem::studies
