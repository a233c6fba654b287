// What a planner tells while it works, for a console, a log or a Python callback: the plan
// before the runs, then each run as it finishes.
#pragma once

#include <cstddef>
#include <string>

#include "rfem/studies/record.hpp"

namespace rfem::studies {

class ProgressSink {
public:
    virtual ~ProgressSink() = default;
    /// A line about the plan, before any run (no newline).
    virtual void planned(const std::string& line) = 0;
    /// The `done`-th of `total` runs finished. Called from the executor's workers, one call at
    /// a time.
    virtual void finished(const BenchRecord& record, size_t done, size_t total) = 0;
};

/// "[  3/44] n = 2    reference              dt=0.0001       ok             0.010 s CPU" (no newline).
std::string progressLine(const BenchRecord& record, size_t done, size_t total);

}  // namespace rfem::studies
