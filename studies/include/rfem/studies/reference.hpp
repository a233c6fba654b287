// The reference solution of `rfem bench` at one n: Newmark average acceleration at steps 2h, h,
// h/2; the Richardson extrapolation of (h, h/2) is the reference, the same of (2h, h) estimates
// its error, and at small n dopri5 at rtol 1e-11 checks it independently.
#pragma once

#include <string>
#include <vector>

#include "rfem/studies/run_spec.hpp"

namespace rfem::studies {

/// Fills the error fields of an ok record from its traces; a run that did not reach the end
/// keeps them unmeasured.
void measureErrors(BenchRecord& record, const TipSeries& traces, const TipSeries& reference);

/// (4 fine − coarse) / 3: for a second-order method with steps h and h/2 whose error expands
/// in h² (Newmark's average acceleration is symmetric), accurate to O(h⁴).
TipSeries richardson(const TipSeries& coarse, const TipSeries& fine);

/// The step h ≤ 1e-4 s such that 2h, h and h/2 all divide the output interval.
double referenceStep(double outputInterval);

/// A Newmark run of the scene of `base` at n and step dt, never cancelled.
RunSpec newmarkReference(const RunSpec& base, int n, double dt, double hhtAlpha = 0.0);

/// Where the reference runs of one n are in the list of reference runs.
struct ReferencePlan {
    int n = 0;
    size_t coarse = 0, mid = 0, fine = 0, check = 0;
    bool hasCheck = false;
};

/// Appends the reference runs of n (step h) on the scene of `base` to `specs`.
ReferencePlan planReference(const RunSpec& base, int n, double h, std::vector<RunSpec>& specs);

struct Reference {
    TipSeries traces;
    double displacementError = 0.0;  ///< Estimated max error of U2, U3, U [m].
    double relativeError = 0.0;      ///< Estimated max error over the traces / their peaks.
    std::string report;              ///< Lines for the console: the estimate and the check.
};

/// "reference: newmark (average acceleration), Richardson extrapolation of dt = …" (a line).
std::string referenceHeader(double h);

/// The reference from its finished runs; `sweep` is only read for the report (the ratio of the
/// smallest error judged to the reference's).
Reference evaluateReference(const ReferencePlan& plan, const std::vector<RunOutcome>& runs,
                            const std::vector<RunOutcome>& sweep);

}  // namespace rfem::studies
