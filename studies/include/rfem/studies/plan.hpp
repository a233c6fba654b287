// What `rfem bench` runs: for each method its settings, grouped in families (one line of the
// work-precision chart each), loosest (cheapest) first so that a family can stop at its first
// timeout. Pure data, no solving.
#pragma once

#include <string>
#include <vector>

namespace rfem::studies {

/// One run of a sweep: scene overrides on top of the scene and beam.n.
struct SweepPoint {
    std::string setting;                 ///< Short, e.g. "dt=0.95*limit" or "rtol=1e-06".
    std::vector<std::string> overrides;  ///< "solver.key=value".
    /// CPU time of this point over the previous one's when known (fixed steps: the step ratio),
    /// else 0: a point predicted over the budget is not run.
    double costOverPrevious = 0.0;
    /// Meant to be unstable (rk4 at 1.05 × its stability limit): its divergence confirms the
    /// limit, and is reported as "unstable (as predicted)", not as a failure.
    bool predictedUnstable = false;
};

/// Settings of one method that form one line of the chart, e.g. "cvode-bdf order 2".
struct Family {
    std::string method;  ///< A method name (maybe not in methodNames(): then skipped).
    std::string label;   ///< Legend text, ASCII.
    std::vector<SweepPoint> points;
};

/// The methods the bench knows how to sweep, in the order of the report.
const std::vector<std::string>& benchMethodNames();

/// The families of `method` at a link whose RK4 stability limit is `rk4Limit` [s]. Throws
/// std::invalid_argument for a name not in benchMethodNames().
std::vector<Family> familiesOf(const std::string& method, double rk4Limit);

/// "1e-06"-style short number for settings.
std::string shortNumber(double v);

}  // namespace rfem::studies
