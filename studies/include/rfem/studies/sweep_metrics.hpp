// What `rfem sweep` measures of each run, gathered from the samples as they come (the traces
// are not kept): the peaks of the tip traces, the residual vibration after the maneuver, the
// energies at the end.
#pragma once

#include <array>
#include <cstddef>

#include "rfem/integrators.hpp"
#include "rfem/scene.hpp"

namespace rfem::studies {

/// When a joint profile has come to rest [s]: constant at once (0); cycloidal and spin-up at
/// start + duration (a spin-up then turns at a constant rate: its base no longer accelerates);
/// keyframes at the last knot.
double profileRestTime(const JointProfile& profile);
/// The latest rest time of the scene's joints (0 for a fixed base).
double restTime(const Scene& scene);

/// The metrics of one run, U2, U3, θ, U in that order [m, m, rad, m].
struct SweepMetrics {
    std::array<double, 4> peak{};      ///< max |trace| over the run.
    std::array<double, 4> peakTime{};  ///< The first time of that peak [s].
    double restTime = 0.0;             ///< When the last joint profile has come to rest [s].
    /// Half the peak-to-peak excursion of each trace over the samples at t ≥ restTime: the
    /// amplitude of the vibration left after the maneuver, about whatever static offset the
    /// link keeps (a free vibration A cos ωt about c gives A). NaN if no sample is that late.
    std::array<double, 4> residual{};
    double kineticEnd = 0.0, elasticEnd = 0.0;  ///< At the last sample [J].
    double lastTime = 0.0;                      ///< Of the last sample [s].
    size_t samples = 0;
};

/// Feeds samples in time order; result() any time.
class SweepMetricsAccumulator {
public:
    explicit SweepMetricsAccumulator(double restTime);
    void add(const Sample& sample);
    SweepMetrics result() const;

private:
    SweepMetrics m_;
    std::array<double, 4> lo_{}, hi_{};
    size_t lateSamples_ = 0;
};

}  // namespace rfem::studies
