#include "rfem/studies/sweep_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rfem::studies {

double profileRestTime(const JointProfile& profile) {
    switch (profile.kind) {
        case JointProfile::Kind::Constant: return 0.0;
        case JointProfile::Kind::Cycloidal:
        case JointProfile::Kind::SpinUp: return profile.start + profile.duration;
        case JointProfile::Kind::Keyframes: return profile.times.empty() ? 0.0 : profile.times.back();
    }
    return 0.0;
}

double restTime(const Scene& scene) {
    double t = 0.0;
    for (const DhJoint& j : scene.model.base.joints) t = std::max(t, profileRestTime(j.profile));
    return t;
}

SweepMetricsAccumulator::SweepMetricsAccumulator(double restTime) {
    m_.restTime = restTime;
    lo_.fill(std::numeric_limits<double>::infinity());
    hi_.fill(-std::numeric_limits<double>::infinity());
}

void SweepMetricsAccumulator::add(const Sample& s) {
    const std::array<double, 4> v{s.tip.U2, s.tip.U3, s.tip.theta, s.tip.U};
    // a sample at the rest time up to rounding of the output grid counts as after it
    const bool late = s.t >= m_.restTime - 1e-9 * std::max(1.0, std::abs(m_.restTime));
    for (size_t k = 0; k < 4; ++k) {
        if (std::abs(v[k]) > m_.peak[k]) m_.peak[k] = std::abs(v[k]), m_.peakTime[k] = s.t;
        if (late) lo_[k] = std::min(lo_[k], v[k]), hi_[k] = std::max(hi_[k], v[k]);
    }
    lateSamples_ += late ? 1 : 0;
    m_.kineticEnd = s.energy.kinetic, m_.elasticEnd = s.energy.elastic, m_.lastTime = s.t;
    ++m_.samples;
}

SweepMetrics SweepMetricsAccumulator::result() const {
    SweepMetrics m = m_;
    for (size_t k = 0; k < 4; ++k)
        m.residual[k] = lateSamples_ > 0 ? 0.5 * (hi_[k] - lo_[k]) : std::numeric_limits<double>::quiet_NaN();
    return m;
}

}  // namespace rfem::studies
