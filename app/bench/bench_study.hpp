// The pieces of one work-precision study: a run of the scene at n with overrides, its tip
// traces, their errors against a reference, and a Richardson-extrapolated reference.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "bench/bench_record.hpp"
#include "bench/budgeted_pool.hpp"
#include "rfem/scene.hpp"

namespace rfem::app::bench {

/// Tip traces at the output times of a run.
struct TipSeries {
    std::vector<double> t;
    std::vector<TipDisplacement> tip;
};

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

/// Max |a − reference| and that over the reference's peak, per trace (U2, U3, theta, U), over
/// the samples both have at the same times.
struct TraceComparison {
    std::array<double, 4> maxAbs{}, maxRel{};
    size_t samplesCompared = 0;
};
TraceComparison compareTraces(const TipSeries& a, const TipSeries& reference);

/// Fills the error fields of an ok record from its traces; a run that did not reach the end
/// keeps them unmeasured.
void measureErrors(BenchRecord& record, const TipSeries& traces, const TipSeries& reference);

/// (4 fine − coarse) / 3: for a second-order method with steps h and h/2 whose error expands
/// in h² (Newmark's average acceleration is symmetric), accurate to O(h⁴).
TipSeries richardson(const TipSeries& coarse, const TipSeries& fine);

}  // namespace rfem::app::bench
