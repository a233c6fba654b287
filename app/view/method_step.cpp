#include "view/method_step.hpp"

#include <algorithm>
#include <cmath>

#include "rfem/integrators.hpp"

namespace rfem::view {

double stepForMethod(const Scene& scene, const std::string& previousMethod, const ModelFigures& figures) {
    const SolverOptions& solver = scene.solver;
    const double dt = solver.dt, interval = scene.time.outputInterval;
    if (stepsSpanOutputs(solver.method)) {
        if (stepsSpanOutputs(previousMethod)) return dt;
        const double period = figures.omegaFirst > 0.0 ? 2.0 * M_PI / figures.omegaFirst : 0.0;
        const double step = period > 0.0 ? period / kCollocationStepsPerPeriod : kCollocationFallbackStep;
        return std::min(step, scene.time.end);
    }
    if (fixedStepExplicit(solver)) {
        const double limit = figures.omegaMax > 0.0 ? explicitStabilityLimit(solver, figures.omegaMax) : interval;
        if (dt <= interval && dt < limit) return dt;
        return std::min(kExplicitStepFraction * limit, interval);
    }
    if (solver.method == "newmark") return dt <= interval ? dt : std::min(kNewmarkStep, interval);
    return dt;  // the adaptive methods do not use dt
}

}  // namespace rfem::view
