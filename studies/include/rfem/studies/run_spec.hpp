// One solver run of a study: a scene, changed by dotted-key overrides as `--set` takes them,
// under a CPU budget, and what came of it (its record and its tip traces).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rfem/scene.hpp"
#include "rfem/studies/record.hpp"
#include "rfem/studies/run_budget.hpp"
#include "rfem/studies/tip_series.hpp"

namespace rfem::studies {

/// One solver run to make: `scene` with `overrides` (or a modified scene and none), labelled.
struct RunSpec {
    std::shared_ptr<const Scene> scene;  ///< Shared: the runs of a study use one scene.
    std::string sceneName;               ///< In error messages, e.g. the scene's file.
    std::vector<std::string> overrides;  ///< "dotted.key=value", applied after beam.n.
    int n = 0;                           ///< beam.n of the run; 0: the scene's.
    std::string method, family, setting; ///< The label its record carries.
    bool budgeted = true;                ///< false: references, never cancelled.
};

struct RunOutcome {
    BenchRecord record;  ///< Errors not yet measured.
    TipSeries traces;
    double peakRotation = 0.0;  ///< Largest |φ| of any element [rad] (small-angle variants; else 0).
};

/// Runs `spec`. A method not in methodNames() is "unavailable" without running; overrides the
/// scene rejects make a "failed" record.
RunOutcome runSpec(const RunSpec& spec, RunBudget& budget);

}  // namespace rfem::studies
