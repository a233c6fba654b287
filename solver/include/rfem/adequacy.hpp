// Is the chosen model adequate for the run? The estimates behind the adequacy warnings that
// `rfem run`, `rfem snapshot`, `rfem bench` and the viewer's model panel all show: the linear
// variant spun past the first natural frequency, a small-angle variant whose element rotations
// leave its range, a method that cannot integrate the variant, an RK4 step above its limit.
#pragma once

#include <string>
#include <vector>

#include "rfem/model.hpp"
#include "rfem/scene.hpp"

namespace rfem {

/// Figures of a compiled model for its scene.
struct ModelFigures {
    int dofs = 0;                 ///< 6n generalised coordinates.
    double omegaMax = 0.0;        ///< Highest natural frequency [rad/s] (highestFrequency).
    double rk4Limit = 0.0;        ///< Largest stable RK4 step 2√2/ω_max [s] (0 for a rigid link).
    double omegaFirst = 0.0;      ///< Lowest natural frequency of the resting link [rad/s] (lowestFrequency).
    double peakJointRate = 0.0;   ///< Largest |ψ̇| of the rotary joints over the run [rad/s].
};

/// Figures of a compiled model for its scene. Costs a few sparse solves (~1 ms at n = 6).
ModelFigures computeModelFigures(const Model& model, const Scene& scene);

/// The figures adequacyWarnings() reads for this scene, and only those: ω_1 and the joint
/// rates for the linear variant, ω_max for rk4 (a run's warnings cost nothing otherwise).
/// After a run, pass its RunResult::omegaMax as `knownOmegaMax` [rad/s] (0 when it did not check
/// stability) and afterRun = true: ω_max is then not computed again (at n = 30 000 that would
/// double the run's memory), and an rk4 run that skipped its check has shown its stability itself.
ModelFigures warningFigures(const Model& model, const Scene& scene, double knownOmegaMax = 0.0, bool afterRun = false);

/// Largest |ψ̇| of a joint profile over [0, horizon], sampled at 400 points [rad/s or m/s].
double peakProfileRate(const JointProfile& profile, double horizon);

/// Rotations beyond this leave the small-angle range of the linearised transform (5) and SDE
/// strain (34) [rad]: there sin φ ≈ φ is off by φ²/6 ≈ 0.7 % and cos φ ≈ 1 by φ²/2 = 2 %.
constexpr double kSmallAngleLimit = 0.2;

/// Largest |φ| of any RFE in the state y = [q_1, q̇_1, …] (12 per RFE) [rad].
double peakElementRotation(const std::vector<double>& y);

/// Whether the warnings depend on the run's element rotations (a small-angle variant with
/// moving elements): then a run keeps its states' peak rotation for them.
bool warningsNeedRotations(const Scene& scene);

/// Human-readable warnings (one line each, no newline): the linear variant spun beyond the
/// first frequency, rotations of a small-angle variant beyond kSmallAngleLimit (with the exact
/// variant as the remedy), an RK4 step above its stability limit, a method that cannot
/// integrate the variant. `peakRotationRad` is the run's peak element rotation (0 before a run).
std::vector<std::string> adequacyWarnings(const Scene& scene, const ModelFigures& figures, double peakRotationRad);

}  // namespace rfem
