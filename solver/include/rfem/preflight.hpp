// The pre-flight check of a run, one for every front end (rfem run, snapshot, the viewer, the
// studies, embedders): what the run will write, step and hold in memory, estimated from its
// definition alone (no model is built and no frequency computed, so it costs microseconds), and
// whether that fits the machine. Counts are doubles: they are estimates, and never overflow.
#pragma once

#include <string>
#include <vector>

#include "rfem/integrators.hpp"
#include "rfem/machine_facts.hpp"
#include "rfem/model.hpp"

namespace rfem {

/// What the caller does with the run besides integrating it.
struct PreflightRequest {
    std::string csvPath;              ///< The CSV the traces go to (integral rows); empty: none.
    double bytesPerKeptSample = 0.0;  ///< Memory each output sample keeps [B]; 0: streamed.
    double csvCommentBytes = 0.0;     ///< The `# ` provenance lines before the CSV's header [B].
};

/// What a run will take.
struct RunEstimate {
    double outputRows = 0.0;       ///< Output samples, t = 0 included: the CSV's data rows.
    double csvBytes = 0.0;         ///< Size of the CSV [B] (comments, header and rows); 0 without one.
    double steps = 0.0;            ///< Steps of the whole run; 0 for an adaptive method (its steps
                                   ///< follow the solution and are not known before the run).
    double stepSize = 0.0;         ///< The fixed step [s]: solver.dt as the method rounds it; 0: adaptive.
    double workspaceBytes = 0.0;   ///< Peak memory of the run itself [B]: the process, the model,
                                   ///< the state, the method's work vectors, Jacobian and factorisations.
    double keptSampleBytes = 0.0;  ///< Memory of the samples the caller keeps [B].
    double memoryBytes() const { return workspaceBytes + keptSampleBytes; }
};

/// The estimate of the run of `model` with `solver` over `time` (all valid: validate()).
/// Rows and steps are exact for fixed-step methods unless Newton shortens steps; the CSV size
/// is within ~1 % (a row's length depends on the signs and exponents of its numbers); memory
/// within ~10 % above a few thousand RFEs (per-RFE costs measured per method, peak resident set).
RunEstimate estimateRun(const ModelDefinition& model, const SolverOptions& solver, const TimeGrid& time,
                        const PreflightRequest& request = {});

/// Bytes one integrate() Sample keeps in RunResult::samples: with its state (12n doubles) if
/// RunControl::keepStates.
double sampleBytes(int n, bool keepStates);

/// Above these a run is said to be large, and runs (rfem run warns; the viewer asks first).
constexpr double kWarnOutputRows = 1e7;  ///< Output rows (a CSV of ~1 GB).
constexpr double kWarnSteps = 1e8;       ///< Steps (minutes to hours of CPU at n = 6).

/// One finding: what is wrong and the scene key to change.
struct PreflightFinding {
    std::string key;      ///< Dotted scene key, e.g. "time.end".
    std::string message;  ///< The estimate, the limit and the remedy.
};

/// The estimate and what it means on this machine.
struct PreflightReport {
    RunEstimate estimate;
    std::vector<PreflightFinding> refusals;  ///< It would not fit (the disk, the memory): refuse
                                             ///< unless forced (it may still fit: estimates).
    std::vector<PreflightFinding> warnings;  ///< Above a threshold, or beyond solver.max_steps.
};

/// Estimates the run and checks it against `machine`: refusals when the CSV exceeds the free
/// space of its file system or the memory exceeds the physical memory; warnings above
/// kWarnOutputRows, kWarnSteps and solver.max_steps.
PreflightReport preflight(const ModelDefinition& model, const SolverOptions& solver, const TimeGrid& time,
                          const PreflightRequest& request, const MachineFacts& machine = thisMachine());

/// The estimate in three lines for people ("rows 3001, CSV 346759 B (347 kB)" …), each
/// starting with `indent`.
std::string describeEstimate(const RunEstimate& estimate, const SolverOptions& solver, const std::string& indent = "");
/// A size for people: "347 kB", "1.2 GB" (powers of 1000).
std::string formatBytes(double bytes);

}  // namespace rfem
