// One validation of a model and its run settings, for every caller: the scene loader maps its
// problems to file:line:column, the viewer checks its edits with it, and integrate() refuses
// what it rejects. Keys are the dotted scene paths ("beam.segments[0].E", "solver.dt").
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "rfem/integrators.hpp"
#include "rfem/model.hpp"

namespace rfem {

/// The values a scene key may take: a real or integer interval, with its unit.
struct ValueRange {
    double lo = -std::numeric_limits<double>::infinity();  ///< Lower bound (−∞: none).
    double hi = std::numeric_limits<double>::infinity();   ///< Upper bound (+∞: none).
    bool loOpen = false, hiOpen = false;  ///< Open ends exclude the bound.
    std::string unit;                     ///< Shown after the range, e.g. "Pa" or "s (≤ time.end)".
    bool integer = false;                 ///< Whole numbers only.

    /// Finite, within the bounds (and whole, for an integer range).
    bool contains(double v) const;
    /// "a finite number > 0 Pa", "a number in (0, 1]", "an integer in [1, 5]".
    std::string describe() const;
};

/// The range of the numeric scene key `key` (indices allowed: "beam.segments[2].E",
/// "model.gravity[0]") for a scene whose other values are those given: some ranges depend on
/// them (time.output_dt ≤ time.end, a load's x3 ≤ L, solver.dt by the method). Throws
/// std::invalid_argument for a key that is not numeric.
ValueRange parameterRange(const std::string& key, const ModelDefinition& model, const SolverOptions& solver,
                          const TimeGrid& time);

/// A shear-centre offset beyond this many section sizes √F is refused as a likely mix-up of keys.
constexpr double kMaxShearOffsetSizes = 100.0;

/// The largest n a scene may give (12n states): beyond it the run does not fit in memory.
constexpr long kMaxRfes = 1'000'000;

/// The most output intervals a run may have, time.end / time.output_dt: 2^52 ≈ 4.5e15. A double
/// holds whole numbers exactly up to 2^53, and near t = time.end a step of time.end / 2^52 is
/// still more than the rounding of t, so every count derived from the ratio converts exactly.
constexpr double kMaxOutputIntervals = 4503599627370496.0;  // 2^52
/// The most steps of a method with fixed steps, time.end / solver.dt: 2^51, as rounding dt to
/// divide the output interval at most doubles the count, which then stays within 2^52.
constexpr double kMaxFixedSteps = 2251799813685248.0;  // 2^51

/// The shortest decimal that reads back as v ("0.1", not "0.10000000000000001"), as messages
/// show numbers.
std::string shortestDecimal(double v);

/// What is wrong with one key.
struct ValidationProblem {
    std::string key;      ///< Dotted scene path, e.g. "beam.segments[0].E".
    std::string message;  ///< What is valid, e.g. "must be a finite number > 0 Pa".
};

/// Every problem of the model and its settings, in scene order (time, beam, model, damping,
/// loads, solver, base). Empty when the run can be made.
std::vector<ValidationProblem> validate(const ModelDefinition& model, const SolverOptions& solver,
                                        const TimeGrid& time);

/// Whether the link provably stays in one plane, as model.coordinates = "planar" needs
/// (planar_condition.cpp): a plane containing the link's axis (axis 3 of {r}) and normal to axis
/// 1 or 2 of {r}, such that every moving rotary joint turns about its normal and every moving
/// sliding joint slides within it, gravity and the point loads' forces lie in it and their
/// moments along its normal, and, for the normal along axis 2, no segment has a shear-centre
/// offset e (it lies along axis 2, out of that plane, and couples bending with twist). The
/// base motion is sampled over [0, time.end]. Then the out-of-plane coordinates stay zero
/// (reflection in the plane maps the equations onto themselves) for every variant.
struct PlanarMotion {
    int normalAxis = -1;  ///< 0 or 1: axis 1 or 2 of {r} is the plane's normal; −1: not planar.
    std::vector<ValidationProblem> problems;  ///< When −1: each failed condition at its key.
};
PlanarMotion planarMotion(const ModelDefinition& model, const TimeGrid& time);

/// The problems joined into one message "key: message; key: message" (empty if none).
std::string describeProblems(const std::vector<ValidationProblem>& problems);

}  // namespace rfem
