// Private interface of the time integrators: each one advances the state from one output time
// to the next; the driver in integrate.cpp samples, checks divergence and reports.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "rfem/integrators.hpp"
#include "rfem/validation.hpp"

namespace rfem {

/// A method could not continue; `what()` says why, `t` where.
struct StepperFailure : std::runtime_error {
    StepperFailure(const std::string& message, double time) : std::runtime_error(message), t(time) {}
    double t;
};

/// Adds the counters of `more` (steps, rejections, evaluations, iterations) to `total`.
inline void addCounters(RunStats& total, const RunStats& more) {
    total.steps += more.steps;
    total.rejectedSteps += more.rejectedSteps;
    total.rhsEvaluations += more.rhsEvaluations;
    total.jacobianEvaluations += more.jacobianEvaluations;
    total.newtonIterations += more.newtonIterations;
}

/// The whole steps of about h that span (t0, tout], at least one. The count is checked before
/// it is converted: validate() bounds it for a run, but Simulation::advanceTo may be asked to
/// cross any span.
inline long stepsAcross(double t0, double tout, double h) {
    const double steps = std::ceil((tout - t0) / h - 1e-9);
    if (!(steps <= 2.0 * kMaxFixedSteps))
        throw StepperFailure("advancing from t = " + std::to_string(t0) + " s to " + std::to_string(tout) +
                                 " s would take more than 2^52 steps of " + std::to_string(h) + " s",
                             t0);
    return std::max(1L, static_cast<long>(steps));
}

class Stepper {
public:
    virtual ~Stepper() = default;
    /// Advances y (12n) from the current time to tout > current time. Throws StepperFailure.
    virtual void advanceTo(double tout, double* y) = 0;
    /// Counters so far (cpuSeconds is filled by the driver).
    virtual RunStats stats() const = 0;
    /// The state at the current output time t was re-expressed in other coordinates of the same
    /// physical state (Model::reparametrize): continue from y (12n), forgetting past steps.
    virtual void restartFrom(double t, const double* y) {
        (void)y;
        throw StepperFailure("this method cannot continue from re-expressed coordinates", t);
    }
};

std::unique_ptr<Stepper> makeRk4Stepper(const Model& model, const SolverOptions& options,
                                        double outputInterval);
std::unique_ptr<Stepper> makeDopri5Stepper(const Model& model, const SolverOptions& options,
                                           double outputInterval, const double* y0);
/// y' = f(t, y) of any size, for methods that integrate another system (e.g. modal coordinates).
using OdeRhs = std::function<void(double t, const double* y, double* ydot)>;
class Dopri5Stepper;
std::unique_ptr<Stepper> makeDopri5Stepper(OdeRhs rhs, size_t size, const SolverOptions& options,
                                           double outputInterval, const double* y0);
std::unique_ptr<Stepper> makeModalStepper(const Model& model, const SolverOptions& options,
                                          double outputInterval, const double* y0);
std::unique_ptr<Stepper> makeNewmarkStepper(const Model& model, const SolverOptions& options,
                                            double outputInterval, const double* y0);
/// gauss6 or radau5 (options.method): three-stage collocation, fixed step, dense output.
std::unique_ptr<Stepper> makeCollocationStepper(const Model& model, const SolverOptions& options,
                                                double outputInterval, const double* y0);
std::unique_ptr<Stepper> makeArkodeDirkStepper(const Model& model, const SolverOptions& options, const double* y0);
std::unique_ptr<Stepper> makeCvodeBdfStepper(const Model& model, const SolverOptions& options,
                                             const double* y0);

}  // namespace rfem
