// Linear analysis of the link at rest, once for every user (the run driver's stability check,
// the modal method, the viewer's figures, the studies): the stiffness matrix, the natural
// frequencies and modes, the stability limits of the explicit methods and the step proposed
// for a method.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "rfem/integrators.hpp"
#include "rfem/model.hpp"

namespace rfem {

/// K, the tangent of the SDE forces at rest (q = 0): 6n × 6n, block tridiagonal in 6 × 6
/// blocks [N/m, N/rad, N m/m, N m/rad]. The same for every variant: Ω(q) and the exact
/// variant's finite rotations do not change the tangent at rest. The linearised strain (34)
/// leaves it slightly unsymmetric (a moment arm of Δ/2 on one side); it is returned as is.
Eigen::SparseMatrix<double> stiffnessMatrix(const Model& model);

/// The diagonal of M, 6n [kg, kg m²].
Eigen::VectorXd massDiagonal(const Model& model);

/// Highest natural frequency ω_max [rad/s] of the undamped link at rest: the largest eigenvalue
/// of M⁻¹K by power iteration (accurate to about 1e-6 relative). 0 for a rigid link.
double highestFrequency(const Model& model);

/// Lowest natural frequency ω_1 [rad/s] of the undamped, non-rotating link: subspace inverse
/// iteration on the sparse symmetric part of K (accurate to about 1e-12). 0 for a rigid link.
double lowestFrequency(const Model& model);

/// The natural modes of (M, sym K), lowest first.
struct NaturalModes {
    Eigen::VectorXd omega;   ///< Frequencies [rad/s], ascending.
    Eigen::MatrixXd shapes;  ///< 6n × count, mass-normalised: shapesᵀ M shapes = I.
};
/// The `count` lowest modes (count ≤ 6n) by a dense eigen-decomposition: O((6n)³), for
/// n ≤ kMaxDenseModesRfes. Throws std::invalid_argument beyond it.
NaturalModes naturalModes(const Model& model, int count);
constexpr int kMaxDenseModesRfes = 200;

/// Largest stable step [s] of a fixed-step explicit method on undamped modes up to ω_max:
/// its registry stability radius over ω_max (rk4 2√2/ω_max, fixed-step dopri5 0.99/ω_max).
double explicitStabilityLimit(const SolverOptions& options, double omegaMax);
/// Classical RK4's 2√2/ω_max [s].
double rk4StabilityLimit(double omegaMax);

/// The frequencies a step proposal needs [rad/s] (0: unknown).
struct LinkFrequencies {
    double lowest = 0.0;   ///< ω_1.
    double highest = 0.0;  ///< ω_max.
};
LinkFrequencies linkFrequencies(const Model& model);

/// Steps [s] the proposal uses: Newmark's as in the scenes (traces within ~1e-6 of their peaks
/// on WII), a fraction of the explicit stability limit, and for gauss6 and radau5 a fraction of
/// the first natural period (~30 steps per period: 2e-7 m on WII).
constexpr double kNewmarkStep = 5e-4;
constexpr double kExplicitStepFraction = 0.9;
constexpr double kCollocationStepsPerPeriod = 30.0;
constexpr double kCollocationFallbackStep = 0.02;  ///< When the first frequency is not known.
/// The step of the default method (gauss6) for a scene that gives neither solver.method nor
/// solver.dt (SolverOptions::proposeDt): 200 steps per first natural period. Finer than the
/// viewer's 30, since a load applied at once excites the higher modes: on a cantilever under a
/// 10 N tip step load (1 s, n = 20) 200 give U2 within 4e-5 m of its 0.32 m peak in 4 ms of CPU
/// (30 give 3.4e-3 m; cvode-bdf at its defaults 1.2e-5 m in 7.2 s).
constexpr double kDefaultStepsPerPeriod = 200.0;

/// solver.dt [s] for `solver.method` after a switch from `previous`: the current dt where it
/// is valid for the new method (within one output interval for rk4, newmark and fixed-step
/// dopri5; below the stability limit for the explicit ones), else one that suits it. Switching
/// to gauss6 or radau5 from a method with short steps proposes their long step.
double proposeStep(const SolverOptions& solver, Method previous, const TimeGrid& time, const LinkFrequencies& f);

}  // namespace rfem
