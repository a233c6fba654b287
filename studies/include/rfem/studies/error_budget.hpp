// The error budget of a run against the physical link (the exact variant at converged n and
// converged time integration), split by cause. Each error is a tip trace's (U2, U3, θ, U) max
// over time of |X − X_true| [m, m, rad, m], and that over the peak |X_true|.
//   integration    from the run at h and a second at h/2: (X_h − X_h/2)/(1 − 2^−p), p the
//                  method's order (adaptive methods: the run against one at tolerances/100);
//   discretisation from the exact variant at n, 2n, 4n: Richardson with the order observed
//                  per trace (flagged when the runs are not in the asymptotic range);
//   variant        the variant against exact at the same n (linear also against nonlinear);
//   reduction      a reduced model (modal, planar coordinates) against the unreduced one.
#pragma once

#include <array>
#include <string>

#include "rfem/methods.hpp"
#include "rfem/studies/record.hpp"
#include "rfem/studies/tip_series.hpp"

namespace rfem::studies {

constexpr std::array<const char*, 4> kTraceNames{"U2", "U3", "theta", "U"};
constexpr std::array<const char*, 4> kTraceUnits{"m", "m", "rad", "m"};

/// One error per trace, absolute [m, m, rad, m] and relative to the true peak (NaN: unknown).
struct TraceErrors {
    std::array<double, 4> abs{kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured};
    std::array<double, 4> rel{kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured};
    /// Largest rel over the traces in `selected` (NaN if one of them is unknown).
    double worst(const std::array<bool, 4>& selected) const;
};

/// Peak |X| per trace of a series.
std::array<double, 4> tracePeaks(const TipSeries& series);

/// a − b sample by sample (the samples both have at the same times), times `scale`.
TipSeries seriesDifference(const TipSeries& a, const TipSeries& b, double scale = 1.0);
/// a + b sample by sample.
TipSeries seriesSum(const TipSeries& a, const TipSeries& b);

/// max |error| of a series of errors, and that over `peaks` (a trace whose peak is below 1e-12
/// of the largest displacement peak stays zero: its relative error is NaN).
TraceErrors errorsOf(const TipSeries& errorSeries, const std::array<double, 4>& peaks);

/// Order p of a method's global error in h, 0 for the methods whose step follows tolerances.
int methodOrder(Method method);

/// The integration error of the run at h from it and a run at h/2, order p > 0: the series
/// (X_h − X_h/2)/(1 − 2^−p). p = 0 (adaptive): X_h − X_refined.
TipSeries integrationErrorSeries(const TipSeries& atH, const TipSeries& refined, int order);

/// The limit n → ∞ of the traces at n, 2n, 4n, trace by trace.
struct Extrapolation {
    TipSeries limit;               ///< Richardson with the observed order (or the finest run).
    std::array<double, 4> order{}; ///< Observed order log2(|X_2n − X_n| / |X_4n − X_2n|) (NaN: converged).
    std::array<bool, 4> asymptotic{};  ///< 1 ≤ order ≤ 4: the runs look asymptotic.
    std::string note;              ///< What was assumed where a trace is not asymptotic ("" if all are).
};
Extrapolation extrapolateInN(const TipSeries& coarse, const TipSeries& mid, const TipSeries& fine);

}  // namespace rfem::studies
