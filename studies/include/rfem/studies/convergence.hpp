// The discretisation study: the reference at each n against a finer division, Newmark
// (HHT α = −0.05, dt = h) at twice the largest n; if that run fails, against the largest n.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "rfem/studies/run_spec.hpp"
#include "rfem/studies/tip_series.hpp"

namespace rfem::studies {

/// Max relative error of each trace (U2, U3, theta, U) of the solution at n against the finest.
struct ConvergencePoint {
    int n = 0;
    std::array<double, 4> maxRel{};
};

struct ConvergenceStudy {
    int referenceN = 0;  ///< The n compared against.
    std::vector<ConvergencePoint> points;
    std::string title;  ///< Of its chart: what the comparison is against.
    std::string note;   ///< Why the fallback to the largest n, if taken (a line); else empty.
};

/// The run of the scene of `base` at 2 × largestN with step h, never cancelled.
RunSpec convergenceRun(const RunSpec& base, int largestN, double h);

/// The study from the references at `ns` (increasing) and the finished convergenceRun.
ConvergenceStudy convergenceStudy(const std::vector<int>& ns, const std::vector<TipSeries>& references,
                                  const RunOutcome& finest, double h);

/// "discretisation error (max over traces, relative) against n = …:  n = …: …" (no newline).
std::string convergenceSummary(const ConvergenceStudy& study);

}  // namespace rfem::studies
