// The runs the viewer keeps beside the current one, to compare (n = 3, 6, 12, 24; linear /
// nonlinear / exact; before and after an edit). GL- and ImGui-free: the traces panel and the 3D
// view draw what this decides (which runs, their colours, their peaks, where one diverged).
//
// The run an edit replaces is kept as "the former run" (unpinned): the next edit's former run
// takes its place, so dragging a slider does not flood the list. A pinned run ("keep", or the
// run that "again at 2n" refined) stays until it is removed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "view/solver_handoff.hpp"
#include "view/trace_columns.hpp"

namespace rfem::view {

/// The largest |value| of each tip trace over a run.
struct RunPeaks {
    double U2 = 0.0, U3 = 0.0, theta = 0.0, U = 0.0;  ///< [m], [m], [rad], [m]
};
RunPeaks peaksOf(const TraceColumns& traces);

/// Where and why a run stopped short of its end time (diverged or failed; not cancelled).
struct RunFailure {
    bool failed = false;
    RunStatus status = RunStatus::Ok;
    double time = 0.0;    ///< The output time at which it was detected [s]: the one after the
                          ///< last good sample (integrate() publishes every good one).
    std::string message;  ///< The solver's report: what happened and the likely cause.
};
RunFailure failureOf(const ResultsView& run);
/// The note beside the mark on the trace: "diverged at t = 10.44 s: physical instability"
/// (the cause as the message names it, if it does).
std::string failureNote(const RunFailure& failure);

/// "n = 6, nonlinear, gauss6": what tells runs of one scene apart.
std::string runLabel(const Scene& scene);

/// The colour of overlay slot k (RGBA in [0, 1]); none is one of the current run's trace colours.
Eigen::Vector4f overlayColor(int slot);

struct KeptRun {
    ResultsView results;
    TraceColumns traces;
    RunPeaks peaks;
    RunFailure failure;
    std::string label;
    int colorSlot = 0;  ///< Kept while the run is kept: removing another run never recolours it.
    bool pinned = false;
    bool shown = true;  ///< Overlaid in the plots and as a ghost in 3D.
};

class RunOverlays {
public:
    static constexpr int kColorSlots = 8;  ///< At most this many runs are kept; the oldest goes first.

    /// Keeps a run the current one replaced. Unpinned: replaces the former unpinned one.
    /// Runs without two samples (cancelled at once) are not kept.
    void keep(ResultsView results, TraceColumns traces, bool pinned);
    void remove(std::size_t index);
    void clear() { runs_.clear(); }

    const std::vector<KeptRun>& runs() const { return runs_; }
    std::vector<KeptRun>& runs() { return runs_; }
    bool empty() const { return runs_.empty(); }

private:
    std::vector<KeptRun> runs_;  // oldest first
};

/// One kept run's curve of one trace, as the plots take it.
struct OverlayCurve {
    std::string label;
    const double* t = nullptr;
    const double* y = nullptr;
    std::size_t count = 0;
    Eigen::Vector4f color;
    const RunFailure* failure = nullptr;  ///< Non-null: mark this run's failure on the chart.
};
/// The curves of `column` (e.g. &TraceColumns::U2) of every shown kept run, oldest first.
std::vector<OverlayCurve> overlayCurves(const RunOverlays& overlays, std::vector<double> TraceColumns::*column);

/// The scene again with twice the RFEs (the "again at 2n" of a convergence study).
Scene refinedScene(const Scene& scene);

}  // namespace rfem::view
