#include "rfem/studies/error_budget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tip_components.hpp"

namespace rfem::studies {
namespace {

TipDisplacement fromArray(const std::array<double, 4>& v) { return {v[0], v[1], v[2], v[3]}; }

// The samples of a and b at the same times, combined by f.
template <class F>
TipSeries combine(const TipSeries& a, const TipSeries& b, F f) {
    TipSeries out;
    const size_t count = std::min(a.t.size(), b.t.size());
    for (size_t i = 0; i < count; ++i) {
        if (std::abs(a.t[i] - b.t[i]) > 1e-9 * std::max(1.0, b.t[i])) break;
        const auto x = asArray(a.tip[i]), y = asArray(b.tip[i]);
        std::array<double, 4> v{};
        for (int k = 0; k < 4; ++k) v[k] = f(x[k], y[k], k);
        out.t.push_back(a.t[i]);
        out.tip.push_back(fromArray(v));
    }
    return out;
}

std::array<double, 4> maxAbs(const TipSeries& s) {
    std::array<double, 4> m{};
    for (const TipDisplacement& d : s.tip) {
        const auto v = asArray(d);
        for (int k = 0; k < 4; ++k) m[k] = std::max(m[k], std::abs(v[k]));
    }
    return m;
}

}  // namespace

double TraceErrors::worst(const std::array<bool, 4>& selected) const {
    double w = 0.0;
    for (int k = 0; k < 4; ++k) {
        if (!selected[k]) continue;
        if (std::isnan(rel[k])) {
            if (std::isnan(abs[k])) return kNotMeasured;
            continue;  // a trace that stays zero: no relative error to judge
        }
        w = std::max(w, rel[k]);
    }
    return w;
}

std::array<double, 4> tracePeaks(const TipSeries& series) { return maxAbs(series); }

TipSeries seriesDifference(const TipSeries& a, const TipSeries& b, double scale) {
    return combine(a, b, [scale](double x, double y, int) { return scale * (x - y); });
}

TipSeries seriesSum(const TipSeries& a, const TipSeries& b) {
    return combine(a, b, [](double x, double y, int) { return x + y; });
}

TraceErrors errorsOf(const TipSeries& errorSeries, const std::array<double, 4>& peaks) {
    TraceErrors e;
    if (errorSeries.t.empty()) return e;
    e.abs = maxAbs(errorSeries);
    const double scale = std::max({peaks[0], peaks[1], peaks[3]});
    for (int k = 0; k < 4; ++k) {
        const bool staysZero = k == 2 ? peaks[k] < 1e-14 : peaks[k] <= 1e-12 * scale;  // [rad], [m]
        e.rel[k] = staysZero || peaks[k] <= 0.0 ? kNotMeasured : e.abs[k] / peaks[k];
    }
    return e;
}

int methodOrder(Method method) {
    switch (method) {
        case Method::Rk4: return 4;
        case Method::Newmark: return 2;
        case Method::Gauss6: return 6;
        case Method::Radau5: return 5;
        case Method::Dopri5:     // adaptive unless solver.fixed_step (then 5: the caller knows)
        case Method::CvodeBdf:
        case Method::ArkodeDirk:
        case Method::Modal:
        case Method::Static: return 0;  // no time steps: no integration order
    }
    return 0;
}

TipSeries integrationErrorSeries(const TipSeries& atH, const TipSeries& refined, int order) {
    const double factor = order > 0 ? 1.0 / (1.0 - std::pow(2.0, -order)) : 1.0;
    return seriesDifference(atH, refined, factor);
}

Extrapolation extrapolateInN(const TipSeries& coarse, const TipSeries& mid, const TipSeries& fine) {
    Extrapolation x;
    const std::array<double, 4> d1 = maxAbs(seriesDifference(mid, coarse)), d2 = maxAbs(seriesDifference(fine, mid));
    const std::array<double, 4> peaks = maxAbs(fine);
    std::array<double, 4> factor{};  // limit = fine + factor (fine − mid)
    for (int k = 0; k < 4; ++k) {
        if (d2[k] <= 1e-13 * std::max(peaks[k], 1e-300) || d2[k] == 0.0) {
            x.order[k] = kNotMeasured, x.asymptotic[k] = true, factor[k] = 0.0;  // converged to round-off
            continue;
        }
        const double ratio = d1[k] / d2[k];
        if (ratio <= 1.25) {  // not converging yet: the finest run, its error taken as the last change
            x.order[k] = ratio > 0.0 ? std::log2(ratio) : kNotMeasured;
            x.asymptotic[k] = false;
            factor[k] = 1.0;
            char text[200];
            std::snprintf(text, sizeof text, "%s: not converging in n (changes %.2g then %.2g); ", kTraceNames[k], d1[k],
                          d2[k]);
            x.note += text;
            continue;
        }
        const double p = std::min(std::log2(ratio), 8.0);
        x.order[k] = std::log2(ratio);
        x.asymptotic[k] = x.order[k] >= 1.0 && x.order[k] <= 4.0;
        factor[k] = 1.0 / (std::pow(2.0, p) - 1.0);
        if (!x.asymptotic[k]) {
            char text[160];
            std::snprintf(text, sizeof text, "%s: observed order %.2f, not yet asymptotic; ", kTraceNames[k], x.order[k]);
            x.note += text;
        }
    }
    x.limit = combine(fine, mid, [&](double f, double m, int k) { return f + factor[k] * (f - m); });
    return x;
}

}  // namespace rfem::studies
