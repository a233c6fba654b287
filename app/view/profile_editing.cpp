#include "view/profile_editing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rfem::view {

const std::vector<std::string>& profileKindNames() {
    static const std::vector<std::string> names = {"constant", "cycloidal", "spin-up", "keyframes"};
    return names;
}

int profileKindIndex(JointProfile::Kind kind) {
    switch (kind) {
        case JointProfile::Kind::Constant: return 0;
        case JointProfile::Kind::Cycloidal: return 1;
        case JointProfile::Kind::SpinUp: return 2;
        case JointProfile::Kind::Keyframes: return 3;
    }
    return 0;
}

JointProfile::Kind profileKindAt(int index) {
    static const JointProfile::Kind kinds[] = {JointProfile::Kind::Constant, JointProfile::Kind::Cycloidal,
                                               JointProfile::Kind::SpinUp, JointProfile::Kind::Keyframes};
    if (index < 0 || index > 3) throw std::out_of_range("profile kind index " + std::to_string(index));
    return kinds[index];
}

JointProfile convertProfile(const JointProfile& profile, JointProfile::Kind kind, double horizon) {
    if (kind == profile.kind) return profile;
    JointProfile out = profile;
    out.kind = kind;
    out.initial = evaluateProfile(profile, 0.0).value;
    if (!(out.duration > 0.0)) out.duration = 1.0;
    switch (kind) {
        case JointProfile::Kind::Constant: break;
        case JointProfile::Kind::Cycloidal:
            if (profile.kind != JointProfile::Kind::Cycloidal) out.final = evaluateProfile(profile, horizon).value;
            if (out.final == out.initial) out.final = out.initial + 1.0;  // a visible default move
            break;
        case JointProfile::Kind::SpinUp:
            if (out.rate == 0.0) out.rate = 1.0;
            break;
        case JointProfile::Kind::Keyframes: out = keyframesOf(profile, horizon); break;
    }
    return out;
}

ProfileDistance profileDistance(const JointProfile& a, const JointProfile& b, double horizon) {
    ProfileDistance d;
    const int count = 4000;
    const double end = horizon > 0.0 ? horizon : 1.0;
    for (int k = 0; k <= count; ++k) {
        const double t = end * k / count;
        const JointValue x = evaluateProfile(a, t), y = evaluateProfile(b, t);
        d.value = std::max(d.value, std::abs(x.value - y.value));
        d.velocity = std::max(d.velocity, std::abs(x.velocity - y.velocity));
    }
    return d;
}

JointProfile keyframesOf(const JointProfile& profile, double horizon, double tolerance) {
    const double end = horizon > 0.0 ? horizon : 1.0;
    // the knots must include where the profile is not smooth: its maneuver's start and end
    std::vector<double> knots = {0.0, end};
    if (profile.kind == JointProfile::Kind::Cycloidal || profile.kind == JointProfile::Kind::SpinUp)
        for (double b : {profile.start, profile.start + profile.duration})
            if (b > kMinKnotSpacing && b < end - kMinKnotSpacing) knots.push_back(b);
    if (profile.kind == JointProfile::Kind::Keyframes)
        for (double b : profile.times)
            if (b > kMinKnotSpacing && b < end - kMinKnotSpacing) knots.push_back(b);
    std::sort(knots.begin(), knots.end());

    JointProfile out;
    out.kind = JointProfile::Kind::Keyframes;
    out.initial = evaluateProfile(profile, 0.0).value;
    const auto setKnots = [&](const std::vector<double>& times) {
        out.times = times;
        out.values.clear(), out.velocities.clear(), out.accelerations.clear();
        for (double t : times) {
            const JointValue v = evaluateProfile(profile, t);
            out.values.push_back(v.value), out.velocities.push_back(v.velocity), out.accelerations.push_back(v.acceleration);
        }
    };
    // halve every interval whose Hermite strays beyond the tolerance, until none does
    for (int pass = 0; pass < 30; ++pass) {
        setKnots(knots);
        std::vector<double> refined;
        bool split = false;
        for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
            refined.push_back(knots[i]);
            const double a = knots[i], b = knots[i + 1];
            double error = 0.0;
            for (int k = 1; k < 16; ++k) {
                const double t = a + (b - a) * k / 16.0;
                const JointValue x = evaluateProfile(profile, t), y = evaluateProfile(out, t);
                error = std::max({error, std::abs(x.value - y.value), std::abs(x.velocity - y.velocity)});
            }
            if (error > tolerance && b - a > 4.0 * kMinKnotSpacing) {
                refined.push_back(0.5 * (a + b));
                split = true;
            }
        }
        refined.push_back(knots.back());
        knots = refined;
        if (!split) break;
    }
    setKnots(knots);
    return out;
}

std::string describeConversion(const JointProfile& before, const JointProfile& after, double horizon) {
    const ProfileDistance d = profileDistance(before, after, horizon);
    const std::vector<std::string>& names = profileKindNames();
    char text[200];
    if (after.kind == JointProfile::Kind::Keyframes)
        std::snprintf(text, sizeof text, "keyframes: %zu knots, within %.2g (value) and %.2g (rate) of the %s over %.3g s",
                      after.times.size(), d.value, d.velocity,
                      names[static_cast<std::size_t>(profileKindIndex(before.kind))].c_str(), horizon);
    else
        std::snprintf(text, sizeof text, "%s: differs from the %s by up to %.3g (value) and %.3g (rate) over %.3g s",
                      names[static_cast<std::size_t>(profileKindIndex(after.kind))].c_str(),
                      names[static_cast<std::size_t>(profileKindIndex(before.kind))].c_str(), d.value, d.velocity, horizon);
    return text;
}

double dragKnot(JointProfile& p, int index, double t, double value) {
    const int count = static_cast<int>(p.times.size());
    if (index < 0 || index >= count) return t;
    // the first knot stays at t >= 0: the simulation starts there
    const double lo = index > 0 ? p.times[index - 1] + kMinKnotSpacing : 0.0;
    const double hi = index + 1 < count ? p.times[index + 1] - kMinKnotSpacing : INFINITY;
    t = std::clamp(t, lo, std::max(lo, hi));
    p.times[index] = t;
    p.values[index] = value;
    return t;
}

int insertKnot(JointProfile& p, double t) {
    for (double k : p.times)
        if (std::abs(k - t) < kMinKnotSpacing) return -1;
    const JointValue v = evaluateProfile(p, t);
    const auto at = std::upper_bound(p.times.begin(), p.times.end(), t) - p.times.begin();
    p.times.insert(p.times.begin() + at, t);
    p.values.insert(p.values.begin() + at, v.value);
    if (!p.velocities.empty()) p.velocities.insert(p.velocities.begin() + at, v.velocity);
    if (!p.accelerations.empty()) p.accelerations.insert(p.accelerations.begin() + at, v.acceleration);
    return static_cast<int>(at);
}

bool removeKnot(JointProfile& p, int index) {
    if (p.times.size() <= 2 || index < 0 || index >= static_cast<int>(p.times.size())) return false;
    p.times.erase(p.times.begin() + index);
    p.values.erase(p.values.begin() + index);
    if (!p.velocities.empty()) p.velocities.erase(p.velocities.begin() + index);
    if (!p.accelerations.empty()) p.accelerations.erase(p.accelerations.begin() + index);
    return true;
}

int nearestKnot(const JointProfile& p, double t, double value, double timeRadius, double valueRadius) {
    int best = -1;
    double bestDistance = 1.0;  // in units of the radii: inside the ellipse only
    for (int i = 0; i < static_cast<int>(p.times.size()); ++i) {
        const double d = std::hypot((p.times[i] - t) / timeRadius, (p.values[i] - value) / valueRadius);
        if (d <= bestDistance) {
            bestDistance = d;
            best = i;
        }
    }
    return best;
}

ProfileCurves sampleProfile(const JointProfile& profile, double t0, double t1, int count) {
    count = std::max(count, 2);
    ProfileCurves c;
    for (int k = 0; k < count; ++k) {
        const double t = t0 + (t1 - t0) * k / (count - 1);
        const JointValue v = evaluateProfile(profile, t);
        c.t.push_back(t);
        c.value.push_back(v.value);
        c.velocity.push_back(v.velocity);
        c.acceleration.push_back(v.acceleration);
    }
    return c;
}

double peakRate(const JointProfile& profile, double horizon) {
    double peak = 0.0;
    const ProfileCurves c = sampleProfile(profile, 0.0, std::max(horizon, 1e-6), 400);
    for (double v : c.velocity) peak = std::max(peak, std::abs(v));
    return peak;
}

}  // namespace rfem::view
