// Time integration of the equations of motion and the sampled outputs of a run.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "rfem/methods.hpp"
#include "rfem/model.hpp"

namespace rfem {

/// How to integrate. Every field is a scene key `solver.<name>` or `time.<name>`.
struct SolverOptions {
    Method method = Method::Gauss6;    ///< The method (methods.hpp: the registry). gauss6: its
                                       ///< steps are not bound by the stiff axial and shear modes.
    double rtol = 1e-8;                ///< Relative tolerance of adaptive methods, in (0, 1).
    double atol = 1e-10;               ///< Absolute tolerance [m, rad, m/s, rad/s], in (0, 1).
    double dt = 1e-4;                  ///< Step of fixed-step methods [s]; rounded down so
                                       ///< that it divides the output interval.
    bool proposeDt = false;            ///< gauss6, radau5: replace dt when the run starts by
                                       ///< one from the link's first natural period (analysis.hpp:
                                       ///< kDefaultStepsPerPeriod). The scene loader sets it for
                                       ///< a file that gives neither solver.method nor solver.dt.
    JacobianKind jacobian = JacobianKind::Analytic;  ///< Implicit methods: analytic or banded difference quotients.
    int maxOrder = 5;                  ///< cvode-bdf: highest BDF order, 1..5. Orders 3–5 are not
                                       ///< A-stable: on undamped stiff links 2 can be far cheaper.
    double hhtAlpha = 0.0;             ///< newmark: HHT-α in [−1/3, 0]; 0 is average acceleration,
                                       ///< < 0 damps the highest frequencies. Typical: −0.05.
    bool fixedStep = false;            ///< dopri5: fixed steps of dt instead of error control.
    int modes = 12;                    ///< modal: number of modes m of (M, K) kept, ≥ 1.
    bool checkStability = true;        ///< Fixed-step explicit methods: refuse a dt above the
                                       ///< stability limit before the run (else detect divergence).
    long maxSteps = 10'000'000;        ///< Step budget over the whole run.
    double divergenceLimit = 0.0;      ///< Tip displacement [m] taken as divergence; 0: the
                                       ///< link length L (the small-deflection model has left
                                       ///< its range long before), 3L for the exact variant.
};

/// The time grid of a run.
struct TimeGrid {
    double end = 30.0;           ///< Final time [s], > 0; required in a scene file (30: WII's).
    double outputInterval = 0.01;  ///< Output interval [s], in (0, end].
};

/// Counters of one run (all methods fill what applies to them).
struct RunStats {
    long steps = 0;                ///< Accepted steps.
    long rejectedSteps = 0;        ///< Error-test and convergence failures.
    long rhsEvaluations = 0;       ///< Right-hand-side evaluations (incl. for difference Jacobians).
    long jacobianEvaluations = 0;  ///< Jacobian evaluations.
    long newtonIterations = 0;     ///< Nonlinear iterations of implicit methods.
    double cpuSeconds = 0.0;       ///< CPU time of the integration [s].
    double lastStepSize = 0.0;     ///< Last step size used [s].
    long reparametrizations = 0;   ///< Exact variant: restarts with rotation vectors re-expressed.
    double equilibriumResidual = 0.0;  ///< static: largest unbalanced generalised force at the
                                       ///< equilibrium, M·q̈ at rest [N, N m].
};

/// One output sample.
struct Sample {
    double t = 0.0;           ///< Time [s].
    TipDisplacement tip;      ///< U2, U3, θ, U.
    Energies energy;          ///< Kinetic (in {0}) and elastic energy [J].
    std::vector<double> y;    ///< Full state [q_1, q̇_1, …] (12n); empty unless requested.
    double elementRotation = 0.0;  ///< Largest |φ| of any RFE [rad] (RunControl::elementRotations).
};

enum class RunStatus {
    Ok,         ///< Reached the end time.
    Diverged,   ///< The solution left the model's range (non-finite or tip beyond the limit).
    Failed,     ///< The integrator could not continue (e.g. step size underflow).
    Cancelled,  ///< The caller asked to stop.
    Invalid,    ///< The model or the settings fail validate() (validation.hpp): nothing was run.
};
std::string statusName(RunStatus s);

/// Why a run stopped early, as far as the driver can tell.
enum class FailureCause {
    None,
    ExplicitStepTooLarge,  ///< dt above the stability limit of an explicit method (numerical).
    PhysicalInstability,   ///< The linearised equations have an eigenvalue with positive real part.
    SolverFailure,         ///< Newton failure, step size underflow, step budget, bad input.
    Unknown,               ///< Divergence with no cause identified.
};
std::string causeName(FailureCause c);

/// Result of a run. Samples are those computed before any failure; they are never altered.
struct RunResult {
    RunStatus status = RunStatus::Ok;
    FailureCause cause = FailureCause::None;
    std::string message;   ///< For any status but Ok: what happened, where, and the likely cause.
    Method method = Method::Gauss6;
    RunStats stats;
    std::vector<Sample> samples;
    /// For a fixed-step explicit method with solver.check_stability: the highest natural
    /// frequency ω_max [rad/s] of the link and the method's largest stable step [s] on it
    /// (0 if not checked).
    double omegaMax = 0.0, stabilityLimit = 0.0;
};

/// Called with each new sample, in time order, on the integrating thread. The sample is valid
/// only during the call; copy what you keep.
using SampleCallback = std::function<void(const Sample&)>;

/// What a caller controls about one run besides the method.
struct RunControl {
    bool keepStates = false;                 ///< Store the full state in every sample (12n doubles each).
    bool elementRotations = false;           ///< Compute Sample::elementRotation (the adequacy
                                             ///< warnings' peak, without keeping the states).
    bool keepSamples = true;                 ///< Store the samples in RunResult::samples; false:
                                             ///< only onSample sees them (a caller that streams
                                             ///< them saves the memory, and its page faults).
    bool energies = true;                    ///< Compute Sample::energy; false: left zero, for a
                                             ///< caller that reads no energy (the output samples'
                                             ///< energies are 5–13 % of a run).
    SampleCallback onSample;                 ///< Optional, called with each new sample.
    const std::atomic<bool>* cancel = nullptr;  ///< Optional, polled once per output interval.
    std::vector<double> initialState;        ///< y(0) (12n); empty: at rest, undeformed.
};

/// Integrates from t = 0 up to grid.end, sampling every grid.outputInterval. Settings that fail
/// validate() give RunStatus::Invalid with the problems in the message; nothing is run.
RunResult integrate(const Model& model, const SolverOptions& options, const TimeGrid& grid,
                    const RunControl& control = {});

/// How a method uses solver.dt (the registry's StepUse; dopri5 with fixed_step is explicit).
StepUse stepUse(const SolverOptions& options);
/// The fixed-step explicit ones (rk4, dopri5 with fixed_step) are bound by a stability limit;
/// they and newmark step at most one output interval; gauss6 and radau5 take fixed steps that
/// may span many outputs (interpolated); the rest ignore dt.
bool fixedStepExplicit(const SolverOptions& options);
bool stepsWithinOutputInterval(const SolverOptions& options);
bool stepsSpanOutputs(Method method);

}  // namespace rfem
