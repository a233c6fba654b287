// The stepping API (simulation.hpp) and the method factory.
#include "rfem/simulation.hpp"

#include <cmath>

#include "rfem/analysis.hpp"
#include "rfem/validation.hpp"
#include "equilibrium_solve.hpp"
#include "stepper.hpp"

namespace rfem {
namespace {

// One case per method: -Wswitch (an error in our builds) catches a registry row without one.
std::unique_ptr<Stepper> makeStepper(const Model& model, const SolverOptions& o, double interval, const double* y0) {
    switch (o.method) {
        case Method::Rk4: return makeRk4Stepper(model, o, interval);
        case Method::Dopri5: return makeDopri5Stepper(model, o, interval, y0);
        case Method::Newmark: return makeNewmarkStepper(model, o, interval, y0);
        case Method::Gauss6:
        case Method::Radau5: return makeCollocationStepper(model, o, interval, y0);
        case Method::CvodeBdf: return makeCvodeBdfStepper(model, o, y0);
        case Method::ArkodeDirk: return makeArkodeDirkStepper(model, o, y0);
        case Method::Modal: return makeModalStepper(model, o, interval, y0);
        case Method::Static: return makeStaticStepper(model, o);
    }
    throw StepperFailure("unknown method", 0.0);
}

void checkSize(const Model& model, const std::vector<double>& y) {
    if (y.size() != static_cast<size_t>(model.stateSize()))
        throw std::invalid_argument("the state has " + std::to_string(y.size()) + " values; the model has " +
                                    std::to_string(model.stateSize()) + " states (12 per RFE)");
}

}  // namespace

Simulation::Simulation(const Model& model, const SolverOptions& options, double outputInterval, double t0,
                       const std::vector<double>& y0)
    : model_(model), options_(options), t_(t0), y_(static_cast<size_t>(model.stateSize()), 0.0) {
    const std::vector<ValidationProblem> problems =
        validate(model.definition(), options, TimeGrid{outputInterval, outputInterval});
    if (!problems.empty()) throw std::invalid_argument(describeProblems(problems));
    if (!y0.empty()) {
        checkSize(model, y0);
        y_ = y0;
    }
    if (model.stateSize() == 0) return;
    if (options_.proposeDt && stepsSpanOutputs(options_.method)) {
        // the step of the default method for a scene that gives none: from the first frequency
        const double omega = lowestFrequency(model);
        options_.dt = omega > 0.0 ? 2.0 * M_PI / omega / kDefaultStepsPerPeriod : kCollocationFallbackStep;
        options_.proposeDt = false;
    }
    if (model.definition().coordinates == Coordinates::Planar) {
        // validate() passed, so the plane exists; the view is built once per simulation
        const PlanarMotion plane = planarMotion(model.definition(), TimeGrid{outputInterval, outputInterval});
        planeNormal_ = plane.normalAxis < 0 ? 1 : plane.normalAxis;
        planar_ = std::make_unique<Model>(model.planarView(planeNormal_));
        enterPlanar(y_);
    }
    try {
        stepper_ = planar_ ? makeStepper(*planar_, options_, outputInterval, z_.data())
                           : makeStepper(model, options_, outputInterval, y_.data());
        if (t0 != 0.0) stepper_->restartFrom(t0, planar_ ? z_.data() : y_.data());
    } catch (const StepperFailure& f) {
        throw IntegrationError(f.what(), f.t);
    }
}

Simulation::~Simulation() = default;

void Simulation::enterPlanar(const std::vector<double>& y) {
    z_.assign(static_cast<size_t>(planar_->stateSize()), 0.0);
    planar_->projectPlanar(y.data(), z_.data());
    std::vector<double> back(y.size());
    planar_->embedPlanar(z_.data(), back.data());
    for (size_t k = 0; k < y.size(); ++k)
        if (back[k] != y[k])
            throw std::invalid_argument("model.coordinates = \"planar\": the state has an out-of-plane component (state " +
                                        std::to_string(k % 12) + " of RFE " + std::to_string(k / 12 + 1) + " = " +
                                        std::to_string(y[k]) + "); use model.coordinates = \"full\"");
}

void Simulation::advanceTo(double t) {
    if (!(t > t_)) throw std::invalid_argument("advanceTo: the time " + std::to_string(t) + " s is not after " +
                                               std::to_string(t_) + " s");
    if (stepper_) {
        try {
            if (planar_) {
                stepper_->advanceTo(t, z_.data());
                // y_'s out-of-plane entries are zero already (enterPlanar, reparametrize keep them so)
                planar_->scatterPlanar(z_.data(), y_.data());
            } else {
                stepper_->advanceTo(t, y_.data());
            }
        } catch (const StepperFailure& f) {
            throw IntegrationError(f.what(), f.t);
        }
    }
    t_ = t;
}

void Simulation::reset(double t, const std::vector<double>& y) {
    checkSize(model_, y);
    if (planar_) enterPlanar(y);
    y_ = y;
    t_ = t;
    if (!stepper_) return;
    try {
        stepper_->restartFrom(t, planar_ ? z_.data() : y_.data());
    } catch (const StepperFailure& f) {
        throw IntegrationError(f.what(), f.t);
    }
}

bool Simulation::reparametrize() {
    if (!stepper_ || !model_.reparametrize(y_.data())) return false;
    try {
        // a rotation vector about the plane's normal stays about it: the state stays planar
        if (planar_) planar_->projectPlanar(y_.data(), z_.data());
        stepper_->restartFrom(t_, planar_ ? z_.data() : y_.data());
    } catch (const StepperFailure& f) {
        throw IntegrationError(f.what(), f.t);
    }
    return true;
}

RunStats Simulation::stats() const { return stepper_ ? stepper_->stats() : RunStats{}; }

}  // namespace rfem
