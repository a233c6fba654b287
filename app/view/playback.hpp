// The time line of the viewer: play, pause, step, scrub, speed and loop over the samples that
// exist so far. While the solver is still computing, playback cannot pass the computed front:
// it waits there and follows the results as they stream in.
#pragma once

#include <vector>

#include "view/solver_handoff.hpp"

namespace rfem::view {

struct Playback {
    double time = 0.0;      ///< Shown time [s].
    bool playing = true;
    double speed = 1.0;     ///< Simulated seconds per wall second.
    bool loop = false;      ///< At the end of a finished run, start again at 0.

    /// Advances by `wallSeconds` of real time. `front` is the last computed time, `end` the
    /// run's end time, `complete` whether the run has finished (no more samples will come).
    void advance(double wallSeconds, double front, double end, bool complete);
    /// Advances by a fixed simulated time (the --frames mode), with the same limits.
    void advanceSimulated(double simulatedSeconds, double front, double end, bool complete);
    /// One output interval forward (or back with a negative count); pauses.
    void step(int count, double outputInterval, double front);
    /// Jumps to t (clamped to [0, front]).
    void scrub(double t, double front);
};

/// Index of the sample to show at time t: the last one with sample.t ≤ t (0 if none).
std::size_t sampleIndexAt(const std::vector<SharedSample>& samples, double t);

}  // namespace rfem::view
