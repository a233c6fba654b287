// What the model panel shows about a scene besides its settings: size, frequencies, the RK4
// step limit, and warnings when the chosen variant is out of its range.
#pragma once

#include <string>
#include <vector>

#include "rfem/model.hpp"
#include "rfem/scene.hpp"
#include "view/view_sample.hpp"

namespace rfem::view {

struct ModelFigures {
    int dofs = 0;                 ///< 6n generalised coordinates.
    double omegaMax = 0.0;        ///< Highest natural frequency [rad/s] (rfem::highestFrequency).
    double rk4Limit = 0.0;        ///< Largest stable RK4 step 2√2/ω_max [s] (0 for a rigid link).
    double omegaFirst = 0.0;      ///< Lowest natural frequency of the clamped, resting link [rad/s] (rfem::lowestFrequency).
    double peakJointRate = 0.0;   ///< Largest |ψ̇| of the rotary joints over the run [rad/s].
};

/// Figures of a compiled model for its scene. Costs a few sparse solves: call on change only.
ModelFigures computeModelFigures(const Model& model, const Scene& scene);

/// Largest |φ| of any RFE over the samples (bending and twist rotations) [rad].
double peakRotation(const std::vector<SharedSample>& samples);

/// Rotations beyond this leave the small-angle range of the linearised transform (5) and SDE
/// strain (34) [rad]: there sin φ ≈ φ is off by φ²/6 ≈ 0.7 % and cos φ ≈ 1 by φ²/2 = 2 %.
constexpr double kSmallAngleLimit = 0.2;

/// Human-readable warnings for the panel: the linear variant spun beyond the first
/// frequency, rotations of a small-angle variant beyond kSmallAngleLimit (with the exact
/// variant as the remedy), an RK4 step above its stability limit, a method that cannot
/// integrate the variant.
std::vector<std::string> modelWarnings(const Scene& scene, const ModelFigures& figures, double peakRotationRad);

}  // namespace rfem::view
