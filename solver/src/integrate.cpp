// The run driver: output grid, sampling, divergence checks, statistics and failure reports.
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <complex>
#include <cmath>
#include <ctime>
#include <sstream>

#include "scratch_buffer.hpp"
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
    std::vector<double>& q = scratchBuffer(ScratchSlot::SampleCoordinates, static_cast<size_t>(model.dofs()));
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
    const Eigen::EigenSolver<Eigen::MatrixXd> es(J, false);
    if (es.info() != Eigen::Success) return false;
    out = es.eigenvalues()[0];
    for (int k = 1; k < es.eigenvalues().size(); ++k)
        if (es.eigenvalues()[k].real() > out.real()) out = es.eigenvalues()[k];
    return true;
}

// Diagnoses a divergence: an explicit step above its limit is numerical; a linearisation
// with an eigenvalue of clearly positive real part at the last good state is physical.
void diagnoseDivergence(const Model& model, const SolverOptions& options, const Sample& bad, const Sample& lastGood,
                        const std::vector<double>& lastGoodState, double limit, const RunStats& stats, RunResult& result) {
    std::ostringstream msg;
    msg << "the solution diverged (" << options.method << ") at t = " << bad.t << " s, step " << stats.steps
        << ", last step size " << stats.lastStepSize << " s: ";
    if (!std::isfinite(bad.tip.U2 + bad.tip.U3 + bad.tip.theta + bad.tip.U))
        msg << "the state is no longer finite. ";
    else
        msg << "the tip displacement (|U2| = " << std::abs(bad.tip.U2) << " m, |U3| = " << std::abs(bad.tip.U3)
            << " m) exceeds the divergence limit " << limit << " m. ";
    msg << "Last good output: t = " << lastGood.t << " s. ";
    result.cause = FailureCause::Unknown;
    if (fixedStepExplicit(options)) {
        const double omega = estimateOmegaMax(model), dtLimit = explicitStabilityLimit(options, omega);
        if (stats.lastStepSize > dtLimit) {
            msg << "Cause: numerical instability: the step " << stats.lastStepSize << " s is above the " << options.method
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
        msg << "Suspected cause: the linear variant omits the stiffening Ω(q) of large deflections.";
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


double rk4StabilityLimit(double omegaMax) { return 2.0 * std::sqrt(2.0) / omegaMax; }

// DOPRI5's stability region reaches the imaginary axis to about 3.3
double explicitStabilityLimit(const SolverOptions& o, double omegaMax) {
    return o.method == "rk4" ? rk4StabilityLimit(omegaMax) : 3.3 / omegaMax;
}

double estimateOmegaMax(const Model& model) {
    const int nd = model.dofs();
    if (nd == 0) return 0.0;
    const LinkDivision& div = model.division();
    // power iteration on the symmetric M^{-1/2} K M^{-1/2}, K applied matrix-free
    Eigen::VectorXd invSqrtM(nd);
    for (int i = 0; i < model.rfeCount(); ++i) {
        const RigidElement& el = div.elements[i + 1];
        invSqrtM.segment<6>(6 * i) = massDiagonal(el).cwiseSqrt().cwiseInverse();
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
    // the exact variant may curl up: its tip can be up to 2L from its undeformed place
    const double defaultLimit = (model.variant() == Variant::Exact ? 3.0 : 1.0) * model.division().length;
    const double limit = options.divergenceLimit > 0.0 ? options.divergenceLimit : defaultLimit;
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

    if (options.checkStability && fixedStepExplicit(options) && model.stateSize() > 0) {
        const double omega = estimateOmegaMax(model), dtLimit = explicitStabilityLimit(options, omega);
        const double dt = grid.outputInterval / std::max(1.0, std::ceil(grid.outputInterval / options.dt - 1e-9));
        result.omegaMax = omega;
        result.stabilityLimit = dtLimit;
        if (dt > dtLimit) {
            std::ostringstream msg;
            msg << options.method << " with dt = " << dt << " s would be unstable: the stability limit is " << dtLimit
                << " s (" << (options.method == "rk4" ? "2√2" : "3.3") << "/ω_max, ω_max = " << omega
                << " rad/s). Remedy: solver.dt below " << dtLimit << " s, or an implicit method (newmark, cvode-bdf).";
            result.status = RunStatus::Failed;
            result.cause = FailureCause::ExplicitStepTooLarge;
            result.message = msg.str();
            return result;
        }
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
            else if (options.method == "gauss6" || options.method == "radau5")
                stepper = makeCollocationStepper(model, options, grid.outputInterval, y.data());
            else if (options.method == "modal")
                stepper = makeModalStepper(model, options, grid.outputInterval, y.data());
            else if (options.method == "arkode-dirk")
                stepper = makeArkodeDirkStepper(model, options, y.data());
            else if (options.method == "cvode-bdf")
                stepper = makeCvodeBdfStepper(model, options, y.data());
            else
                throw StepperFailure("unknown method '" + options.method + "'", 0.0);
        }
    } catch (const StepperFailure& f) {
        result.status = RunStatus::Failed;
        result.cause = FailureCause::SolverFailure;
        result.message = f.what();
        return result;
    }

    std::vector<double> lastGood = y;  // the state of the last accepted sample, for diagnoses
    long reparametrizations = 0;
    const long outputs = std::lround(std::ceil(grid.end / grid.outputInterval - 1e-9));
    // the last accepted sample: the back of result.samples, or `latest` when they are not kept
    const bool keep = control.keepSamples;
    Sample latest = makeSample(model, 0.0, y, keepStates);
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
        if (stepper) {
            try {
                stepper->advanceTo(tout, y.data());
            } catch (const StepperFailure& f) {
                result.status = RunStatus::Failed;
                result.cause = FailureCause::SolverFailure;
                std::ostringstream msg;
                msg << f.what() << " (t = " << f.t << " s after " << stepper->stats().steps
                    << " steps; last good output t = " << last().t << " s)";
                if (model.variant() == Variant::Linear)
                    msg << ". Suspected cause: the linear variant is physically unstable under this base motion.";
                result.message = msg.str();
                break;
            }
        }
        if (stepper && model.reparametrize(y.data())) {
            try {
                stepper->restartFrom(tout, y.data());
            } catch (const StepperFailure& f) {
                result.status = RunStatus::Failed;
                result.cause = FailureCause::SolverFailure;
                result.message = options.method + ": an element turned by more than 5π/4, and its rotation vector was "
                                 "re-expressed at t = " + std::to_string(tout) + " s, but " + f.what();
                break;
            }
            ++reparametrizations;
        }
        const bool finite = finiteState(y);
        Sample s = makeSample(model, tout, y, keepStates);
        const double tipDisplacement = std::hypot(s.tip.U2, s.tip.U3, s.tip.U);
        if (!finite || !(tipDisplacement <= limit)) {
            const RunStats st = stepper ? stepper->stats() : RunStats{};
            result.status = RunStatus::Diverged;
            diagnoseDivergence(model, options, s, last(), lastGood, limit, st, result);
            break;
        }
        lastGood = y;
        if (keep)
            result.samples.push_back(std::move(s));
        else
            latest = std::move(s);
        if (onSample) onSample(last());
    }
    if (stepper) result.stats = stepper->stats();
    result.stats.reparametrizations = reparametrizations;
    result.stats.cpuSeconds = threadCpuSeconds() - cpuStart;
    return result;
}

}  // namespace rfem
