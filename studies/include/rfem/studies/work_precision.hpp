// The work-precision study of `rfem bench` as a planner over the engine: every method over its
// tolerances or steps and over n, each run held to a CPU budget and measured against a
// Richardson-extrapolated reference, and the discretisation error against n (README.md,
// "Work-precision study"). It returns what there is to print and draw; it prints nothing.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "rfem/scene.hpp"
#include "rfem/studies/convergence.hpp"
#include "rfem/studies/executor.hpp"
#include "rfem/studies/progress.hpp"
#include "rfem/studies/record.hpp"
#include "rfem/studies/reference.hpp"

namespace rfem::studies {

struct WorkPrecisionOptions {
    std::vector<std::string> methods;  ///< From benchMethodNames(), in the order of the report.
    std::vector<int> ns;               ///< Numbers of RFEs (sorted and made unique).
    double budgetSeconds = 20.0;       ///< CPU time of one run before it is cancelled, > 0.
    std::string sceneName;             ///< In error messages, e.g. the scene's file.
};

struct WorkPrecisionResult {
    std::vector<int> ns;             ///< Increasing.
    std::vector<double> rk4Limits;   ///< Per n: 2√2/ω_max [s], which the rk4 steps scale.
    double referenceStep = 0.0;      ///< h of the references [s].
    std::vector<BenchRecord> records;  ///< One per planned point: by n, method, family, setting.
    std::vector<Reference> references;  ///< Per n.
    std::vector<double> floors;      ///< Per n: 100 × the reference's relative error (the chart's floor).
    std::string referenceReport;     ///< Lines: the references' error estimates and checks.
    ConvergenceStudy convergence;
    double peakRotation = 0.0;       ///< Largest |φ| of an element in the references [rad] (adequacy warnings).
};

/// A reference run did not succeed: no run can be judged. what() says which and why.
class ReferenceRunFailed : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Runs the study of `scene` (with the user's overrides applied) on `executor`. Throws
/// std::invalid_argument for options out of range (an unknown method, no n, budget ≤ 0) before
/// any run, ReferenceRunFailed after the runs.
WorkPrecisionResult runWorkPrecision(const Scene& scene, const WorkPrecisionOptions& options, Executor& executor,
                                     ProgressSink* progress = nullptr);

}  // namespace rfem::studies
