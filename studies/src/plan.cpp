#include "rfem/studies/plan.hpp"

#include <algorithm>
#include <cstdio>

#include "rfem/methods.hpp"
#include <stdexcept>

namespace rfem::studies {

const std::vector<std::string>& benchMethodNames() {
    // the registry's time integrators, in its order (static solves no motion to compare)
    static const std::vector<std::string> names = [] {
        std::vector<std::string> all = methodNames();
        all.erase(std::remove(all.begin(), all.end(), methodName(Method::Static)), all.end());
        return all;
    }();
    return names;
}

std::string shortNumber(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", v);
    return text;
}

namespace {

std::string setKey(const std::string& key, double value) {
    char text[64];
    std::snprintf(text, sizeof text, "solver.%s=%.17g", key.c_str(), value);
    return text;
}

Family toleranceFamily(const std::string& method, const std::string& label, const std::vector<double>& rtols,
                       const std::vector<std::string>& common = {}) {
    Family f{method, label, {}};
    for (double rtol : rtols) {
        // a tighter tolerance costs at least about as much: predicted from the previous with margin
        SweepPoint v{"rtol=" + shortNumber(rtol), common, f.points.empty() ? 0.0 : 1.3};
        v.overrides.push_back("solver.method=" + method);
        v.overrides.push_back(setKey("rtol", rtol));
        // atol far below rtol: the longitudinal tip trace U is ~1e-3 of the others and must
        // not be judged by the absolute tolerance alone
        v.overrides.push_back(setKey("atol", rtol * 1e-4));
        f.points.push_back(v);
    }
    return f;
}

Family newmarkFamily(double hhtAlpha) {
    Family f{"newmark", hhtAlpha == 0.0 ? "newmark avg. accel." : "newmark HHT a=" + shortNumber(hhtAlpha), {}};
    for (double dt : {1e-2, 3e-3, 1e-3, 3e-4})
        f.points.push_back({"dt=" + shortNumber(dt),
                              {"solver.method=newmark", setKey("dt", dt), setKey("hht_alpha", hhtAlpha)}});
    return f;
}

// gauss6 and radau5: steps spanning many output intervals down to one (Newton tolerances well
// below the errors of the steps); the cost goes about as 1/dt
Family collocationFamily(const std::string& method) {
    Family f{method, method, {}};
    double previous = 0.0;
    for (double dt : {0.1, 0.05, 0.025, 0.01}) {
        f.points.push_back({"dt=" + shortNumber(dt),
                              {"solver.method=" + method, setKey("dt", dt), setKey("rtol", 1e-7), setKey("atol", 1e-9)},
                              previous > 0.0 ? previous / dt : 0.0});
        previous = dt;
    }
    return f;
}

}  // namespace

std::vector<Family> familiesOf(const std::string& name, double rk4Limit) {
    Method method;
    if (!parseMethod(name, method)) throw std::invalid_argument("unknown method '" + name + "'");
    // one case per method of the registry (-Wswitch)
    switch (method) {
        case Method::Rk4: {
            // 1.05 × the limit is meant to blow up (so the up-front check is off): it shows the
            // limit is where it is claimed
            Family f{"rk4", "rk4", {}};
            double previous = 0.0;
            for (double k : {1.05, 0.95, 0.5, 0.25}) {
                f.points.push_back({"dt=" + shortNumber(k) + "*limit",
                                    {"solver.method=rk4", "solver.check_stability=false", setKey("dt", k * rk4Limit)},
                                    previous > 0.0 ? previous / k : 0.0, k > 1.0});
                previous = k;
            }
            return {f};
        }
        // dopri5 and BDF order 5 are stability-limited here: their cost hardly changes with the
        // tolerance, so three settings show their line
        case Method::Dopri5: return {toleranceFamily("dopri5", "dopri5", {1e-4, 1e-7, 1e-10})};
        case Method::Newmark: return {newmarkFamily(0.0), newmarkFamily(-0.05)};
        case Method::Gauss6:
        case Method::Radau5: return {collocationFamily(name)};
        case Method::CvodeBdf:
            return {toleranceFamily("cvode-bdf", "cvode-bdf order 2", {1e-5, 1e-6, 1e-7, 1e-8, 1e-9}, {"solver.max_order=2"}),
                    toleranceFamily("cvode-bdf", "cvode-bdf order 5", {1e-4, 1e-6, 1e-8}, {"solver.max_order=5"})};
        case Method::ArkodeDirk: return {toleranceFamily("arkode-dirk", "arkode-dirk", {1e-4, 1e-5, 1e-6, 1e-7, 1e-8})};
        case Method::Static:  // no motion to compare over steps
            throw std::invalid_argument("'static' solves an equilibrium, not a motion: bench compares time integrators");
        case Method::Modal: {
            Family f{"modal", "modal (rtol 1e-8)", {}};
            for (int m : {6, 12, 24})
                f.points.push_back({"modes=" + std::to_string(m),
                                    {"solver.method=modal", "solver.modes=" + std::to_string(m), setKey("rtol", 1e-8),
                                     setKey("atol", 1e-10)}});
            return {f};
        }
    }
    throw std::invalid_argument("unknown method '" + name + "'");
}

}  // namespace rfem::studies
