#include "view/method_step.hpp"

#include <algorithm>
#include <cmath>

#include "rfem/integrators.hpp"

namespace rfem::view {
namespace {

bool spansOutputs(const std::string& method) { return method == "gauss6" || method == "radau5"; }

}  // namespace

double stepForMethod(const Scene& scene, const std::string& previousMethod, const ModelFigures& figures) {
    const SolverOptions& solver = scene.solver;
    const double dt = solver.dt, interval = scene.time.outputInterval;
    if (spansOutputs(solver.method)) {
        if (spansOutputs(previousMethod)) return dt;
        const double period = figures.omegaFirst > 0.0 ? 2.0 * M_PI / figures.omegaFirst : 0.0;
        const double step = period > 0.0 ? period / kCollocationStepsPerPeriod : kCollocationFallbackStep;
        return std::min(step, scene.time.end);
    }
    const bool explicitFixed = solver.method == "rk4" || (solver.method == "dopri5" && solver.fixedStep);
    if (explicitFixed) {
        const double limit = figures.omegaMax > 0.0 ? explicitStabilityLimit(solver, figures.omegaMax) : interval;
        if (dt <= interval && dt < limit) return dt;
        return std::min(kExplicitStepFraction * limit, interval);
    }
    if (solver.method == "newmark") return dt <= interval ? dt : std::min(kNewmarkStep, interval);
    return dt;  // the adaptive methods do not use dt
}

}  // namespace rfem::view
