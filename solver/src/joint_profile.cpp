// Joint profiles ψ(t) of the base chain with exact derivatives (docs/model.md §3 and §6).
#include <algorithm>
#include <cmath>

#include "rfem/base_motion.hpp"

namespace rfem {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// WI: ψ = a + (b − a)(τ − sin(2πτ)/2π), τ = (t − start)/T.
JointValue cycloidal(const JointProfile& p, double t) {
    const double T = p.duration, delta = p.final - p.initial;
    const double s = t - p.start;
    if (s <= 0.0) return {p.initial, 0.0, 0.0};
    if (s >= T) return {p.final, 0.0, 0.0};
    const double w = kTwoPi / T;
    return {p.initial + delta * (s - std::sin(w * s) / w) / T,
            delta * (1.0 - std::cos(w * s)) / T,
            delta * w * std::sin(w * s) / T};
}

// WII: ψ = ψ0 + (Ω/T)[s²/2 + (T/2π)²(cos(2πs/T) − 1)] for 0 ≤ s ≤ T, ψ0 + Ωs − ΩT/2 after.
JointValue spinUp(const JointProfile& p, double t) {
    const double T = p.duration, W = p.rate;
    const double s = t - p.start;
    if (s <= 0.0) return {p.initial, 0.0, 0.0};
    if (s >= T) return {p.initial + W * s - 0.5 * W * T, W, 0.0};
    const double w = kTwoPi / T;
    return {p.initial + (W / T) * (0.5 * s * s + (std::cos(w * s) - 1.0) / (w * w)),
            (W / T) * (s - std::sin(w * s) / w),
            (W / T) * (1.0 - std::cos(w * s))};
}

// Knot velocity by the slope of the neighbouring chords (zero at the ends): a smooth default.
double knotVelocity(const JointProfile& p, size_t k) {
    if (!p.velocities.empty()) return p.velocities[k];
    const size_t last = p.times.size() - 1;
    if (k == 0 || k == last) return 0.0;
    return (p.values[k + 1] - p.values[k - 1]) / (p.times[k + 1] - p.times[k - 1]);
}

double knotAcceleration(const JointProfile& p, size_t k) {
    return p.accelerations.empty() ? 0.0 : p.accelerations[k];
}

// Quintic Hermite on one interval: matches value, slope and curvature at both knots.
JointValue keyframes(const JointProfile& p, double t) {
    const std::vector<double>& ts = p.times;
    // outside the knots: continue with the end knot's velocity (rest by default)
    if (t <= ts.front()) {
        const double v = knotVelocity(p, 0);
        return {p.values.front() + v * (t - ts.front()), v, 0.0};
    }
    if (t >= ts.back()) {
        const double v = knotVelocity(p, ts.size() - 1);
        return {p.values.back() + v * (t - ts.back()), v, 0.0};
    }
    const size_t k = static_cast<size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin()) - 1;
    const double h = ts[k + 1] - ts[k], s = (t - ts[k]) / h;
    const double y0 = p.values[k], y1 = p.values[k + 1];
    const double v0 = knotVelocity(p, k) * h, v1 = knotVelocity(p, k + 1) * h;
    const double a0 = knotAcceleration(p, k) * h * h, a1 = knotAcceleration(p, k + 1) * h * h;
    // coefficients of y(s) = Σ c_j s^j in the unit interval
    const double c0 = y0, c1 = v0, c2 = 0.5 * a0;
    const double c3 = 10.0 * (y1 - y0) - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1;
    const double c4 = -15.0 * (y1 - y0) + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1;
    const double c5 = 6.0 * (y1 - y0) - 3.0 * v0 - 3.0 * v1 - 0.5 * a0 + 0.5 * a1;
    const double y = c0 + s * (c1 + s * (c2 + s * (c3 + s * (c4 + s * c5))));
    const double dy = c1 + s * (2 * c2 + s * (3 * c3 + s * (4 * c4 + s * 5 * c5)));
    const double ddy = 2 * c2 + s * (6 * c3 + s * (12 * c4 + s * 20 * c5));
    return {y, dy / h, ddy / (h * h)};
}

}  // namespace

JointValue evaluateProfile(const JointProfile& p, double t) {
    switch (p.kind) {
        case JointProfile::Kind::Constant: return {p.initial, 0.0, 0.0};
        case JointProfile::Kind::Cycloidal: return cycloidal(p, t);
        case JointProfile::Kind::SpinUp: return spinUp(p, t);
        case JointProfile::Kind::Keyframes: return keyframes(p, t);
    }
    return {};
}

std::string validateProfile(const JointProfile& p) {
    const bool timed = p.kind == JointProfile::Kind::Cycloidal || p.kind == JointProfile::Kind::SpinUp;
    if (timed && !(p.duration > 0.0 && std::isfinite(p.duration)))
        return "duration must be a finite number > 0 s";
    if (p.kind != JointProfile::Kind::Keyframes) return "";
    if (p.times.size() < 2) return "keyframes need at least 2 knots";
    if (p.values.size() != p.times.size()) return "keyframes need as many values as times";
    if (!p.velocities.empty() && p.velocities.size() != p.times.size())
        return "keyframe velocities must be empty or one per knot";
    if (!p.accelerations.empty() && p.accelerations.size() != p.times.size())
        return "keyframe accelerations must be empty or one per knot";
    for (size_t k = 1; k < p.times.size(); ++k)
        if (!(p.times[k] > p.times[k - 1])) return "keyframe times must increase strictly";
    // outside the knots ψ continues at constant rate: C² needs zero acceleration at the ends
    if (!p.accelerations.empty() && (p.accelerations.front() != 0.0 || p.accelerations.back() != 0.0))
        return "keyframe accelerations at the first and last knot must be 0 (the profile continues at constant rate beyond them)";
    return "";
}

}  // namespace rfem
