// A sweep in one process: its pending points on a pool of threads (the studies' ThreadExecutor),
// each row stored as it finishes.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>

#include "rfem/studies/sweep_store.hpp"
#include "rfem/studies/sweep_study.hpp"

namespace rfem::studies {

struct SweepRunOptions {
    int jobs = 1;  ///< Threads.
    /// For tests of resuming: stop (as if killed) once this many points have been run; 0: never.
    size_t stopAfter = 0;
    /// Raised (e.g. by SIGINT) to stop: the points in flight are cancelled and not stored.
    const std::atomic<bool>* interrupt = nullptr;
    /// Called after each stored point with the points stored and the total, one call at a time.
    std::function<void(size_t done, size_t total)> progress;
};

/// Runs the points `store` lacks and flushes it at the end. Returns how many points were run.
/// Throws std::runtime_error when the CSV cannot be written (the runs stop at once).
size_t runSweepLocal(const SweepStudy& study, SweepStore& store, const SweepRunOptions& options);

}  // namespace rfem::studies
