// The static equilibrium of a link (solver.method = "static"): the configuration q at which
// the loads and gravity are balanced by the springs, with the base frozen at one time (its pose
// kept, its velocities and accelerations zero). Newton's method on the generalised forces, with
// load stepping for the variants whose forces are nonlinear in q.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rfem/model.hpp"
#include "stepper.hpp"

namespace rfem {

/// What solveEquilibrium found.
struct Equilibrium {
    bool converged = false;     ///< q balances the full loads to Newton's tolerances and is stable.
    FailureCause cause = FailureCause::None;  ///< SolverFailure (no convergence) or PhysicalInstability.
    std::vector<double> q;      ///< 6n coordinates [m, rad]; the last converged ones on failure.
    double loadFactor = 0.0;    ///< Share of the loads and gravity q balances (1 when converged).
    long loadSteps = 0;         ///< Load increments accepted.
    long rejectedSteps = 0;     ///< Load increments halved after Newton failed on them.
    long iterations = 0;        ///< Newton iterations, all increments.
    long residualEvaluations = 0, jacobianEvaluations = 0;
    double residual = 0.0;      ///< Largest unbalanced generalised force M·q̈ at rest, at q [N, N m].
    double loadScale = 0.0;     ///< Largest generalised load at the full loads [N, N m] (for scale).
    bool stabilityChecked = false;  ///< The tangent's eigenvalues were computed (n ≤ kMaxStabilityCheckRfes).
    double lowestSquaredFrequency = 0.0;  ///< Smallest real part of eig(M⁻¹ K_T) at q [1/s²].
    std::string message;        ///< Why it failed (empty when converged).
};

/// The stability of the equilibrium is checked by a dense eigen-decomposition up to this n.
constexpr int kMaxStabilityCheckRfes = 60;

/// The equilibrium of `model` with its base frozen at t0 [s]: M q̈(q, q̇ = 0) = 0. Newton from
/// the undeformed state, the loads applied in increments that halve when Newton fails (down to
/// 1/1024 of them), to |Δq_k| ≤ atol + rtol |q_k| (solver.rtol, solver.atol).
Equilibrium solveEquilibrium(const Model& model, const SolverOptions& options, double t0);

/// A stepper that holds the equilibrium (with the base frozen at its start time) at every time:
/// for the viewer and other users of Simulation. Throws StepperFailure when there is none.
std::unique_ptr<Stepper> makeStaticStepper(const Model& model, const SolverOptions& options);

}  // namespace rfem
