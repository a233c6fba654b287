// The run driver: output grid, sampling, divergence checks, statistics and failure reports.
#include <Eigen/Dense>
#include <complex>
#include <cmath>
#include <ctime>
#include <sstream>

#include "rfem/adequacy.hpp"
#include "rfem/analysis.hpp"
#include "rfem/simulation.hpp"
#include "rfem/validation.hpp"
#include "dense_spectrum.hpp"
#include "equilibrium_solve.hpp"
#include "scratch_buffer.hpp"

namespace rfem {
namespace {

double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);  // this thread only: the viewer runs others
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// planeNormal ≥ 0: y's coordinates out of the plane normal to that axis are zero (a planar run)
Sample makeSample(const Model& model, double t, const std::vector<double>& y, const RunControl& control,
                  int planeNormal = -1) {
    Sample s;
    s.t = t;
    std::vector<double>& q = scratchBuffer(ScratchSlot::SampleCoordinates, static_cast<size_t>(model.dofs()));
    for (int i = 0; i < model.rfeCount(); ++i)
        for (int j = 0; j < 6; ++j) q[6 * i + j] = y[12 * i + j];
    s.tip = model.tipDisplacement(q.data());
    if (control.energies)
        s.energy = planeNormal >= 0 ? model.inPlaneEnergies(t, y.data(), planeNormal) : model.energies(t, y.data());
    if (control.elementRotations) s.elementRotation = peakElementRotation(y);
    if (control.keepStates) s.y = y;
    return s;
}

bool finiteState(const std::vector<double>& y) {
    // v · 0 is 0 for every finite v and NaN for ±inf and NaN: one vectorised sum instead of a
    // test per entry (every output sample does this)
    return (Eigen::Map<const Eigen::ArrayXd>(y.data(), static_cast<Eigen::Index>(y.size())) * 0.0).sum() == 0.0;
}

// The largest real part among the eigenvalues of ∂ẏ/∂y at (t, y), with its imaginary part;
// dense, so only for models small enough to decompose quickly.
bool largestGrowthRate(const Model& model, double t, const std::vector<double>& y, std::complex<double>& out) {
    const int n = model.rfeCount();
    if (n == 0 || n > 60) return false;
    BlockJacobian bj;
    model.stateJacobian(t, y.data(), bj);
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(12 * n, 12 * n);
    for (int i = 0; i < n; ++i) {
        J.block<12, 12>(12 * i, 12 * i) = bj.diag[i];
        if (i > 0) J.block<12, 12>(12 * i, 12 * (i - 1)) = bj.lower[i];
        if (i + 1 < n) J.block<12, 12>(12 * i, 12 * (i + 1)) = bj.upper[i];
    }
    Eigen::VectorXcd values;
    if (!generalEigenvalues(J, values)) return false;
    out = values[0];
    for (int k = 1; k < values.size(); ++k)
        if (values[k].real() > out.real()) out = values[k];
    return true;
}

// Diagnoses a divergence: an explicit step above its limit is numerical; a linearisation
// with an eigenvalue of clearly positive real part at the last good state is physical.
void diagnoseDivergence(const Model& model, const SolverOptions& options, const Sample& bad, const Sample& lastGood,
                        const std::vector<double>& lastGoodState, double limit, const RunStats& stats, RunResult& result) {
    std::ostringstream msg;
    msg << "the solution diverged (" << methodName(options.method) << ") at t = " << bad.t << " s, step " << stats.steps
        << ", last step size " << stats.lastStepSize << " s: ";
    if (!std::isfinite(bad.tip.U2 + bad.tip.U3 + bad.tip.theta + bad.tip.U))
        msg << "the state is no longer finite. ";
    else
        msg << "the tip displacement (|U2| = " << std::abs(bad.tip.U2) << " m, |U3| = " << std::abs(bad.tip.U3)
            << " m) exceeds the divergence limit " << limit << " m. ";
    msg << "Last good output: t = " << lastGood.t << " s. ";
    result.cause = FailureCause::Unknown;
    if (fixedStepExplicit(options)) {
        const double omega = highestFrequency(model), dtLimit = explicitStabilityLimit(options, omega);
        if (stats.lastStepSize > dtLimit) {
            msg << "Cause: numerical instability: the step " << stats.lastStepSize << " s is above the " << methodName(options.method)
                << " stability limit " << dtLimit << " s (ω_max = " << omega
                << " rad/s); use solver.dt below it or an implicit method.";
            result.cause = FailureCause::ExplicitStepTooLarge;
            result.message = msg.str();
            return;
        }
    }
    std::complex<double> lambda;
    if (largestGrowthRate(model, lastGood.t, lastGoodState, lambda) && lambda.real() > 1e-3) {
        msg << "Cause: physical instability: the linearised equations at t = " << lastGood.t
            << " s have an eigenvalue " << lambda.real() << (lambda.imag() >= 0 ? " + " : " − ") << std::abs(lambda.imag())
            << "i 1/s (growth ×e every " << 1.0 / lambda.real() << " s)";
        if (std::abs(lambda.imag()) < 1e-3 * std::abs(lambda.real())) msg << ", a positive real eigenvalue";
        msg << ". ";
        if (model.variant() == Variant::Linear)
            msg << "The linear variant omits the stiffening Ω(q): spun faster than its first in-plane frequency it "
                   "has no restoring force (try model.variant = \"nonlinear\").";
        result.cause = FailureCause::PhysicalInstability;
    } else if (model.variant() == Variant::Linear) {
        msg << "Suspected cause: the linear variant omits Ω(q), the coupling of axial (centrifugal) force with rotation that stiffens a spinning link.";
    }
    result.message = msg.str();
}

}  // namespace

std::string statusName(RunStatus s) {
    switch (s) {
        case RunStatus::Ok: return "ok";
        case RunStatus::Diverged: return "diverged";
        case RunStatus::Failed: return "failed";
        case RunStatus::Cancelled: return "cancelled";
        case RunStatus::Invalid: return "invalid";
    }
    return "?";
}

std::string causeName(FailureCause c) {
    switch (c) {
        case FailureCause::None: return "none";
        case FailureCause::ExplicitStepTooLarge: return "explicit step above the stability limit";
        case FailureCause::PhysicalInstability: return "physical instability";
        case FailureCause::SolverFailure: return "solver failure";
        case FailureCause::Unknown: return "unknown";
    }
    return "?";
}


RunResult integrate(const Model& model, const SolverOptions& options, const TimeGrid& grid,
                    const RunControl& control) {
    const SampleCallback& onSample = control.onSample;
    const std::atomic<bool>* cancel = control.cancel;
    RunResult result;
    result.method = options.method;
    const double cpuStart = threadCpuSeconds();
    const std::vector<ValidationProblem> problems = validate(model.definition(), options, grid);
    if (!problems.empty()) {
        result.status = RunStatus::Invalid;
        result.message = describeProblems(problems);
        return result;
    }
    // the exact variant may curl up: its tip can be up to 2L from its undeformed place
    const double defaultLimit = (model.variant() == Variant::Exact ? 3.0 : 1.0) * model.division().length;
    const double limit = options.divergenceLimit > 0.0 ? options.divergenceLimit : defaultLimit;
    if (!control.initialState.empty() && control.initialState.size() != static_cast<size_t>(model.stateSize())) {
        result.status = RunStatus::Failed;
        result.message = "initial state has " + std::to_string(control.initialState.size()) +
                         " values; the model has " + std::to_string(model.stateSize()) + " states";
        return result;
    }

    if (options.method == Method::Static) {  // one output row: the equilibrium at t = 0
        const Equilibrium e = solveEquilibrium(model, options, 0.0);
        result.stats.steps = e.loadSteps;
        result.stats.rejectedSteps = e.rejectedSteps;
        result.stats.newtonIterations = e.iterations;
        result.stats.rhsEvaluations = e.residualEvaluations;
        result.stats.jacobianEvaluations = e.jacobianEvaluations;
        result.stats.equilibriumResidual = e.residual;
        if (e.converged) {
            std::vector<double> y(static_cast<size_t>(model.stateSize()), 0.0);
            for (int i = 0; i < model.rfeCount(); ++i)
                for (int j = 0; j < 6; ++j) y[static_cast<size_t>(12 * i + j)] = e.q[static_cast<size_t>(6 * i + j)];
            Sample s = makeSample(model, 0.0, y, control);
            if (control.onSample) control.onSample(s);
            if (control.keepSamples) result.samples.push_back(std::move(s));
        } else {
            result.status = RunStatus::Failed;
            result.cause = e.cause;
            result.message = "static: " + e.message;
        }
        result.stats.cpuSeconds = threadCpuSeconds() - cpuStart;
        return result;
    }

    if (options.checkStability && fixedStepExplicit(options) && model.stateSize() > 0) {
        const double omega = highestFrequency(model), dtLimit = explicitStabilityLimit(options, omega);
        const double dt = grid.outputInterval / std::max(1.0, std::ceil(grid.outputInterval / options.dt - 1e-9));
        result.omegaMax = omega;
        result.stabilityLimit = dtLimit;
        if (dt > dtLimit) {
            std::ostringstream msg;
            msg << methodName(options.method) << " with dt = " << dt << " s would be unstable: the stability limit is " << dtLimit
                << " s (" << methodInfo(options.method).stabilityFormula << "/ω_max, ω_max = " << omega
                << " rad/s). Remedy: solver.dt below " << dtLimit << " s, or an implicit method (newmark, cvode-bdf).";
            result.status = RunStatus::Failed;
            result.cause = FailureCause::ExplicitStepTooLarge;
            result.message = msg.str();
            return result;
        }
    }

    std::unique_ptr<Simulation> simulation;
    try {
        simulation = std::make_unique<Simulation>(model, options, grid.outputInterval, 0.0, control.initialState);
    } catch (const IntegrationError& f) {
        result.status = RunStatus::Failed;
        result.cause = FailureCause::SolverFailure;
        result.message = f.what();
        return result;
    }
    const bool stepping = model.stateSize() > 0;
    const std::vector<double>& y = simulation->state();
    const int planeNormal = simulation->planeNormal();

    std::vector<double> lastGood = y;  // the state of the last accepted sample, for diagnoses
    long reparametrizations = 0;
    // validate() bounds the ratio by kMaxOutputIntervals, so the count converts exactly
    const long outputs = std::lround(std::ceil(grid.end / grid.outputInterval - 1e-9));
    // the last accepted sample: the back of result.samples, or `latest` when they are not kept
    const bool keep = control.keepSamples;
    Sample latest = makeSample(model, 0.0, y, control, planeNormal);
    if (keep) {
        result.samples.reserve(static_cast<size_t>(outputs) + 1);
        result.samples.push_back(std::move(latest));
    }
    auto last = [&]() -> const Sample& { return keep ? result.samples.back() : latest; };
    if (onSample) onSample(last());
    for (long k = 1; k <= outputs; ++k) {
        if (cancel && cancel->load()) {
            result.status = RunStatus::Cancelled;
            result.message = "cancelled at t = " + std::to_string(last().t) + " s";
            break;
        }
        const double tout = std::min(grid.end, static_cast<double>(k) * grid.outputInterval);
        try {
            simulation->advanceTo(tout);
        } catch (const IntegrationError& f) {
            result.status = RunStatus::Failed;
            result.cause = FailureCause::SolverFailure;
            std::ostringstream msg;
            msg << f.what() << " (t = " << f.time() << " s after " << simulation->stats().steps
                << " steps; last good output t = " << last().t << " s)";
            if (model.variant() == Variant::Linear)
                msg << ". Suspected cause: the linear variant is physically unstable under this base motion.";
            result.message = msg.str();
            break;
        }
        if (stepping) {
            try {
                if (simulation->reparametrize()) ++reparametrizations;
            } catch (const IntegrationError& f) {
                result.status = RunStatus::Failed;
                result.cause = FailureCause::SolverFailure;
                result.message = methodName(options.method) + ": an element turned by more than 5π/4, and its rotation "
                                 "vector was re-expressed at t = " + std::to_string(tout) + " s, but " + f.what();
                break;
            }
        }
        const bool finite = finiteState(y);
        Sample s = makeSample(model, tout, y, control, planeNormal);
        const double tipDisplacement = std::hypot(s.tip.U2, s.tip.U3, s.tip.U);
        if (!finite || !(tipDisplacement <= limit)) {
            result.status = RunStatus::Diverged;
            diagnoseDivergence(model, options, s, last(), lastGood, limit, simulation->stats(), result);
            break;
        }
        lastGood = y;
        if (keep)
            result.samples.push_back(std::move(s));
        else
            latest = std::move(s);
        if (onSample) onSample(last());
    }
    result.stats = simulation->stats();
    result.stats.reparametrizations = reparametrizations;
    result.stats.cpuSeconds = threadCpuSeconds() - cpuStart;
    return result;
}

}  // namespace rfem
