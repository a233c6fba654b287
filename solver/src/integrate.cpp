// The run driver: output grid, sampling, divergence checks, statistics and failure reports.
#include <Eigen/Dense>
#include <cmath>
#include <ctime>
#include <sstream>

#include "stepper.hpp"

namespace rfem {
namespace {

double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);  // this thread only: the viewer runs others
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Sample makeSample(const Model& model, double t, const std::vector<double>& y, bool keepState) {
    Sample s;
    s.t = t;
    std::vector<double> q(static_cast<size_t>(model.dofs()));
    for (int i = 0; i < model.rfeCount(); ++i)
        for (int j = 0; j < 6; ++j) q[6 * i + j] = y[12 * i + j];
    s.tip = model.tipDisplacement(q.data());
    s.energy = model.energies(t, y.data());
    if (keepState) s.y = y;
    return s;
}

bool finiteState(const std::vector<double>& y) {
    for (double v : y)
        if (!std::isfinite(v)) return false;
    return true;
}

std::string divergenceReport(const Model& model, const SolverOptions& options, const Sample& s,
                             double limit, const RunStats& stats) {
    std::ostringstream msg;
    msg << options.method << " diverged at t = " << s.t << " s (step " << stats.steps
        << ", last step size " << stats.lastStepSize << " s): ";
    if (!std::isfinite(s.tip.U2 + s.tip.U3 + s.tip.theta + s.tip.U))
        msg << "the state is no longer finite. ";
    else
        msg << "the tip displacement (|U2| = " << std::abs(s.tip.U2) << " m, |U3| = "
            << std::abs(s.tip.U3) << " m) exceeds the divergence limit " << limit << " m. ";
    if (options.method == "rk4") {
        const double limitDt = rk4StabilityLimit(estimateOmegaMax(model));
        if (stats.lastStepSize > limitDt)
            msg << "Suspected cause: the step " << stats.lastStepSize << " s is above the RK4 stability limit "
                << limitDt << " s (2√2/ω_max); use solver.dt below it or an implicit method.";
        else
            msg << "The step is below the RK4 stability limit " << limitDt
                << " s, so the growth is likely physical. ";
    }
    if (model.variant() == Variant::Linear)
        msg << "Suspected cause: the linear variant omits the stiffening Ω(q) of large deflections; "
               "under fast base rotation it is physically unstable (try model.variant = \"nonlinear\").";
    return msg.str();
}

}  // namespace

std::string statusName(RunStatus s) {
    switch (s) {
        case RunStatus::Ok: return "ok";
        case RunStatus::Diverged: return "diverged";
        case RunStatus::Failed: return "failed";
        case RunStatus::Cancelled: return "cancelled";
    }
    return "?";
}

std::vector<std::string> methodNames() { return {"rk4", "dopri5", "newmark", "cvode-bdf"}; }

double rk4StabilityLimit(double omegaMax) { return 2.0 * std::sqrt(2.0) / omegaMax; }

double estimateOmegaMax(const Model& model) {
    const int nd = model.dofs();
    if (nd == 0) return 0.0;
    const LinkDivision& div = model.division();
    // power iteration on the symmetric M^{-1/2} K M^{-1/2}, K applied matrix-free
    Eigen::VectorXd invSqrtM(nd);
    for (int i = 0; i < model.rfeCount(); ++i) {
        const RigidElement& el = div.elements[i + 1];
        const double Mi[6] = {el.m, el.m, el.m, el.h2 + el.h3, el.h1 + el.h3, el.h1 + el.h2};
        for (int j = 0; j < 6; ++j) invSqrtM[6 * i + j] = 1.0 / std::sqrt(Mi[j]);
    }
    Eigen::VectorXd x = Eigen::VectorXd::Ones(nd), Kx(nd), q(nd);
    for (int k = 0; k < nd; ++k) x[k] = 1.0 + 0.37 * std::sin(1.3 * k);  // no symmetry
    x.normalize();
    double lambda = 0.0;
    // the elastic forces of the linear part only: Ω vanishes at q → 0 scale, so use a tiny q
    const double scale = 1e-12;
    for (int it = 0; it < 500; ++it) {
        q = scale * invSqrtM.cwiseProduct(x);
        model.elasticForces(q.data(), Kx.data());
        Kx = invSqrtM.cwiseProduct(Kx) / scale;
        const double next = x.dot(Kx);
        x = Kx.normalized();
        if (it > 20 && std::abs(next - lambda) < 1e-10 * std::abs(next)) {
            lambda = next;
            break;
        }
        lambda = next;
    }
    return std::sqrt(std::max(lambda, 0.0));
}

RunResult integrate(const Model& model, const SolverOptions& options, const TimeGrid& grid,
                    const RunControl& control) {
    const bool keepStates = control.keepStates;
    const SampleCallback& onSample = control.onSample;
    const std::atomic<bool>* cancel = control.cancel;
    RunResult result;
    result.method = options.method;
    const double cpuStart = threadCpuSeconds();
    const double limit = options.divergenceLimit > 0.0 ? options.divergenceLimit : model.division().length;
    std::vector<double> y(static_cast<size_t>(model.stateSize()), 0.0);
    if (!control.initialState.empty()) {
        if (control.initialState.size() != y.size()) {
            result.status = RunStatus::Failed;
            result.message = "initial state has " + std::to_string(control.initialState.size()) +
                             " values; the model has " + std::to_string(y.size()) + " states";
            return result;
        }
        y = control.initialState;
    }

    std::unique_ptr<Stepper> stepper;
    try {
        if (model.stateSize() > 0) {
            if (options.method == "rk4")
                stepper = makeRk4Stepper(model, options, grid.outputInterval);
            else if (options.method == "dopri5")
                stepper = makeDopri5Stepper(model, options, grid.outputInterval, y.data());
            else if (options.method == "newmark")
                stepper = makeNewmarkStepper(model, options, grid.outputInterval, y.data());
            else if (options.method == "cvode-bdf")
                stepper = makeCvodeBdfStepper(model, options, y.data());
            else
                throw StepperFailure("unknown method '" + options.method + "'", 0.0);
        }
    } catch (const StepperFailure& f) {
        result.status = RunStatus::Failed;
        result.message = f.what();
        return result;
    }

    result.samples.push_back(makeSample(model, 0.0, y, keepStates));
    if (onSample) onSample(result.samples.back());
    const long outputs = std::lround(std::ceil(grid.end / grid.outputInterval - 1e-9));
    for (long k = 1; k <= outputs; ++k) {
        if (cancel && cancel->load()) {
            result.status = RunStatus::Cancelled;
            result.message = "cancelled at t = " + std::to_string(result.samples.back().t) + " s";
            break;
        }
        const double tout = std::min(grid.end, static_cast<double>(k) * grid.outputInterval);
        if (stepper) {
            try {
                stepper->advanceTo(tout, y.data());
            } catch (const StepperFailure& f) {
                result.status = RunStatus::Failed;
                std::ostringstream msg;
                msg << f.what() << " (t = " << f.t << " s after " << stepper->stats().steps
                    << " steps; last good output t = " << result.samples.back().t << " s)";
                if (model.variant() == Variant::Linear)
                    msg << ". Suspected cause: the linear variant is physically unstable under this base motion.";
                result.message = msg.str();
                break;
            }
        }
        const bool finite = finiteState(y);
        Sample s = makeSample(model, tout, y, keepStates);
        const double tipDisplacement = std::hypot(s.tip.U2, s.tip.U3, s.tip.U);
        if (!finite || !(tipDisplacement <= limit)) {
            RunStats st = stepper ? stepper->stats() : RunStats{};
            result.status = RunStatus::Diverged;
            result.message = divergenceReport(model, options, s, limit, st);
            break;
        }
        result.samples.push_back(std::move(s));
        if (onSample) onSample(result.samples.back());
    }
    if (stepper) result.stats = stepper->stats();
    result.stats.cpuSeconds = threadCpuSeconds() - cpuStart;
    return result;
}

}  // namespace rfem
