#include "rfem/adequacy.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "rfem/analysis.hpp"
#include "rfem/base_motion.hpp"
#include "rfem/methods.hpp"

namespace rfem {

double peakProfileRate(const JointProfile& profile, double horizon) {
    constexpr int kPoints = 400;
    const double end = std::max(horizon, 1e-6);
    double peak = 0.0;
    for (int k = 0; k < kPoints; ++k)
        peak = std::max(peak, std::abs(evaluateProfile(profile, end * k / (kPoints - 1)).velocity));
    return peak;
}

ModelFigures computeModelFigures(const Model& model, const Scene& scene) {
    ModelFigures f;
    f.dofs = model.dofs();
    if (f.dofs > 0) {
        f.omegaMax = highestFrequency(model);
        f.rk4Limit = f.omegaMax > 0.0 ? rk4StabilityLimit(f.omegaMax) : 0.0;
        f.omegaFirst = lowestFrequency(model);
    }
    for (const DhJoint& joint : scene.model.base.joints)
        if (joint.type == DhJoint::Type::Rotary)
            f.peakJointRate = std::max(f.peakJointRate, peakProfileRate(joint.profile, scene.time.end));
    return f;
}

ModelFigures warningFigures(const Model& model, const Scene& scene, double knownOmegaMax, bool afterRun) {
    ModelFigures f;
    f.dofs = model.dofs();
    if (f.dofs == 0) return f;
    if (scene.solver.method == Method::Rk4 && (knownOmegaMax > 0.0 || !afterRun)) {
        f.omegaMax = knownOmegaMax > 0.0 ? knownOmegaMax : highestFrequency(model);
        f.rk4Limit = f.omegaMax > 0.0 ? rk4StabilityLimit(f.omegaMax) : 0.0;
    }
    if (scene.model.variant == Variant::Linear) {
        f.omegaFirst = lowestFrequency(model);
        for (const DhJoint& joint : scene.model.base.joints)
            if (joint.type == DhJoint::Type::Rotary)
                f.peakJointRate = std::max(f.peakJointRate, peakProfileRate(joint.profile, scene.time.end));
    }
    return f;
}

double peakElementRotation(const std::vector<double>& y) {
    double peak = 0.0;
    for (std::size_t rfe = 0; rfe < y.size() / 12; ++rfe)
        for (std::size_t j = 3; j < 6; ++j) peak = std::max(peak, std::abs(y[12 * rfe + j]));  // φ1..φ3
    return peak;
}

bool warningsNeedRotations(const Scene& scene) {
    return scene.model.variant != Variant::Exact && scene.model.variant != Variant::Rigid && scene.model.n > 0;
}

std::vector<std::string> adequacyWarnings(const Scene& scene, const ModelFigures& f, double peakRotationRad) {
    std::vector<std::string> warnings;
    std::ostringstream w;
    if (scene.model.variant == Variant::Linear && f.omegaFirst > 0.0 && f.peakJointRate > f.omegaFirst) {
        w << "linear variant: the joints spin at up to " << f.peakJointRate
          << " rad/s, above the first natural frequency " << f.omegaFirst
          << " rad/s; without the stiffening Omega(q) the link is unstable there (use nonlinear)";
        warnings.push_back(w.str());
        w.str("");
    }
    if (peakRotationRad > kSmallAngleLimit && scene.model.variant != Variant::Exact) {
        const double phi2 = peakRotationRad * peakRotationRad;
        w << std::setprecision(3) << "element rotations reach " << peakRotationRad << " rad ("
          << peakRotationRad * 180.0 / M_PI << " deg) > " << kSmallAngleLimit
          << " rad, the small-angle range of the model: sin(phi) ~ phi is off by " << 100.0 * phi2 / 6.0
          << " %, cos(phi) ~ 1 by " << 100.0 * phi2 / 2.0 << " % there, and the link cannot shorten as it bends";
        if (scene.model.variant == Variant::Linear || scene.model.variant == Variant::StaticLinear)
            w << "; the linear variant is unreliable here";
        w << " (model.variant = exact keeps finite rotations)";
        warnings.push_back(w.str());
        w.str("");
        w << std::setprecision(6);
    }
    if (scene.model.variant == Variant::Exact && !methodInfo(scene.solver.method).integratesExact) {
        warnings.push_back(methodName(scene.solver.method) +
                           " projects on the modes of the small-deflection model and cannot integrate the exact "
                           "variant: choose one of " +
                           methodNamesOtherThan(scene.solver.method));
    }
    if (scene.solver.method == Method::Rk4 && f.rk4Limit > 0.0 && scene.solver.dt > f.rk4Limit) {
        w << "rk4: dt = " << scene.solver.dt << " s is above the stability limit " << f.rk4Limit
          << " s (2*sqrt(2)/omega_max); the run will diverge";
        warnings.push_back(w.str());
    }
    return warnings;
}

}  // namespace rfem
