// One row of the work-precision study and its CSV text (columns documented in README.md).
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace rfem::studies {

/// Outcome of a bench run: "ok", "unstable" (diverged), "failed", "timeout" (over the CPU
/// budget, or skipped because a cheaper setting of its family already was), "unavailable"
/// (the method is not built in).
enum class BenchStatus { Ok, Unstable, Failed, Timeout, Unavailable };
std::string benchStatusName(BenchStatus s);

constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

struct BenchRecord {
    std::string method;
    std::string family;   ///< Legend label of its chart line, e.g. "cvode-bdf order 2".
    int n = 0;
    std::string setting;  ///< e.g. "rtol=1e-06".
    BenchStatus status = BenchStatus::Ok;
    /// Max over time of |tip trace − reference| for U2, U3, theta, U [m, m, rad, m] ...
    std::array<double, 4> maxAbsError{kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured};
    /// ... and the same divided by the reference's peak |trace|.
    std::array<double, 4> maxRelError{kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured};
    double cpuSeconds = kNotMeasured;
    long steps = 0, rhsEvaluations = 0, jacobianEvaluations = 0;
    std::string message;  ///< Why a run is not ok.
    /// Meant to be unstable (SweepPoint::predictedUnstable): an `unstable` status confirms it.
    bool predictedUnstable = false;

    double maxRelativeError() const;      ///< Largest of maxRelError (NaN if not measured).
    double maxDisplacementError() const;  ///< Largest of the U2, U3, U absolute errors [m].
    bool unstableAsPredicted() const { return predictedUnstable && status == BenchStatus::Unstable; }
};

/// The CSV header line (no newline).
std::string benchCsvHeader();

/// The whole file: header and one line per record; NaN fields are empty, text fields quoted
/// when they hold a comma, quote or newline. `comments` ("# …\n" lines, csvComments of the
/// provenance) go before the header.
std::string benchCsv(const std::vector<BenchRecord>& records, const std::string& comments = "");

}  // namespace rfem::studies
