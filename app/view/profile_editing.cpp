#include "view/profile_editing.hpp"

#include <algorithm>
#include <cmath>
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
        case JointProfile::Kind::Keyframes: {
            const double end = horizon > 0.0 ? horizon : 1.0;
            out.times.clear();
            out.values.clear();
            out.velocities.clear();
            out.accelerations.clear();
            for (int k = 0; k < 5; ++k) {
                const double t = end * k / 4.0;
                out.times.push_back(t);
                out.values.push_back(evaluateProfile(profile, t).value);
            }
            break;
        }
    }
    return out;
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
