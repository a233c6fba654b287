// The rows of a sweep as they come, and its CSV on disk: rewritten atomically (a temporary
// renamed over it) at most every flush interval and at the end, rows in the order of the
// points whatever order they finish in. A rerun of the same sweep resumes from the file: the
// rows of the same scene (its digest) and the same columns are kept, by their varied values,
// and only the other points are run.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "rfem/studies/sweep_study.hpp"

namespace rfem::studies {

class SweepStore {
public:
    /// `flushSeconds`: the least wall time between two rewrites (a rewrite that takes long
    /// stretches it to ten times its own duration, so a huge study spends little on its file).
    SweepStore(const SweepStudy& study, std::string path, double flushSeconds = 0.5);

    /// Takes the rows of the file at the path that belong to this study. Returns how many;
    /// `note` says why a file there was not used ("" if none was there or it was).
    size_t resume(std::string& note);

    bool done(size_t point) const;
    size_t doneCount() const;
    /// The points without a row, in order.
    std::vector<size_t> pending() const;

    /// Stores the row of `point` and rewrites the file if a flush is due. Thread-safe. Throws
    /// std::runtime_error when the file cannot be written.
    void record(size_t point, std::string line);
    /// Rewrites the file now.
    void flush();
    /// The file's text as the rows stand.
    std::string text() const;

private:
    std::string textLocked() const;
    void flushLocked();

    const SweepStudy& study_;
    std::string path_;
    double flushSeconds_;
    mutable std::mutex mutex_;
    std::vector<std::string> lines_;  // "" for a point without a row
    std::vector<bool> done_;
    size_t doneCount_ = 0;
    std::chrono::steady_clock::time_point lastFlush_;
};

}  // namespace rfem::studies
