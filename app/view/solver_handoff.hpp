// The one place where the viewer's two threads meet (MuJoCo "simulate" style).
//
//   UI thread                         SolverHandoff                       worker thread
//   submit(scene) ───────────────▶ pending request (newest wins) ──▶ takeRequest()
//                                  cancel flag (atomic) ◀────────── polled by integrate()
//   copyNewResults(view) ◀──────── published run: model, samples ◀── publishSample()
//                                  (append only, never mutated)      finishRun()
//   requestQuit() ───────────────▶ quit flag (atomic) ─────────────▶ takeRequest() returns false
//
// Rules that make it race free:
//   * Everything below the mutex is touched only under it, and only briefly: the UI copies the
//     new samples once per frame; the worker appends one sample at a time.
//   * Samples are shared as std::shared_ptr<const ...>: once published they never change, so
//     both threads may read them without a lock after the copy of the pointer.
//   * A new request supersedes the old one: submit() raises the cancel flag, the worker's
//     integrate() sees it within one output interval, and every sample published before that
//     stays available (a cancelled run loses nothing it already computed).
//   * Each run carries a generation number, so a late sample of a cancelled run can never be
//     mixed into the results of its successor.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "rfem/integrators.hpp"
#include "rfem/model.hpp"
#include "rfem/scene.hpp"
#include "view/model_checks.hpp"
#include "view/view_sample.hpp"

namespace rfem::view {


/// What the worker is asked to compute.
struct SolveRequest {
    std::uint64_t generation = 0;  ///< Increases with every submit(); 0 is never used.
    Scene scene;
};

/// State of the run the UI is looking at.
enum class RunPhase {
    Idle,      ///< Nothing submitted yet.
    Queued,    ///< Submitted, the worker has not started it.
    Running,   ///< Samples are streaming in.
    Finished,  ///< integrate() returned; see status and message.
    Invalid,   ///< The scene could not be compiled into a model; see message.
};
std::string runPhaseName(RunPhase phase);

/// The UI thread's copy of the results. copyNewResults() keeps it current; between calls it is
/// the UI's alone.
struct ResultsView {
    std::uint64_t generation = 0;                ///< Run these results belong to.
    std::uint64_t latestSubmitted = 0;           ///< Newest request; > generation: one is queued.
    RunPhase phase = RunPhase::Idle;
    std::shared_ptr<const Model> model;          ///< Model of that run (null until it starts).
    Scene scene;                                 ///< Scene of that run.
    std::vector<SharedSample> samples;           ///< In time order.
    RunStatus status = RunStatus::Ok;            ///< Valid once phase == Finished.
    std::string message;                         ///< Error text for Finished (not Ok) / Invalid.
    RunStats stats;                              ///< Valid once phase == Finished.
    ModelFigures figures;                        ///< Of the model, computed by the worker.
    double wallSeconds = 0.0;                    ///< Wall time since the run started [s].

    double frontTime() const { return samples.empty() ? 0.0 : samples.back()->t; }  ///< [s]
    double endTime() const { return scene.time.end; }                              ///< [s]
    /// Fraction of the run computed, in [0, 1].
    double progress() const;
};

class SolverHandoff {
public:
    // ---- UI thread -----------------------------------------------------------------------
    /// Asks for `scene` to be solved, superseding (and cancelling) any earlier request.
    /// Returns the generation of the new request.
    std::uint64_t submit(const Scene& scene);
    /// Brings `view` up to date: on a new generation it is reset, otherwise only the samples
    /// published since the last call are appended (pointer copies, under one short lock).
    /// Returns the number of samples added.
    std::size_t copyNewResults(ResultsView& view);
    /// Stops the running integration (the "stop" button), or the queued one as soon as it
    /// starts; the samples published so far stay published.
    void cancelRun();
    /// Asks the worker to stop: cancels the running integration and wakes a waiting worker.
    void requestQuit();

    // ---- worker thread -------------------------------------------------------------------
    /// Blocks until there is a request (true, moved into `out`) or quit was asked (false).
    /// Clears the cancel flag for the new run (unless cancelRun() came while it was queued).
    bool takeRequest(SolveRequest& out);
    /// The flag integrate() polls; raised by submit(), cancelRun() and requestQuit().
    const std::atomic<bool>* cancelFlag() const { return &cancel_; }
    /// The run of `generation` has a model and begins integrating.
    void startRun(std::uint64_t generation, std::shared_ptr<const Model> model, const Scene& scene,
                  const ModelFigures& figures = {});
    /// Appends a sample of run `generation` (ignored if a newer run has started).
    void publishSample(std::uint64_t generation, SharedSample sample);
    /// The run of `generation` ended.
    void finishRun(std::uint64_t generation, RunStatus status, const std::string& message,
                   const RunStats& stats);
    /// The scene of `generation` could not be turned into a model.
    void rejectRun(std::uint64_t generation, const Scene& scene, const std::string& message);

    bool quitRequested() const { return quit_.load(); }

private:
    struct PublishedRun {
        std::uint64_t generation = 0;
        RunPhase phase = RunPhase::Idle;
        std::shared_ptr<const Model> model;
        Scene scene;
        std::vector<SharedSample> samples;  // append only
        RunStatus status = RunStatus::Ok;
        std::string message;
        RunStats stats;
        ModelFigures figures;
        double startWallSeconds = 0.0;
        double endWallSeconds = -1.0;  // < 0 while running
    };

    std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<SolveRequest> pending_;   // newest request not yet taken
    bool pendingCancelled_ = false;         // cancelRun() came after pending_ was submitted
    std::uint64_t lastGeneration_ = 0;
    PublishedRun run_;
    std::atomic<bool> cancel_{false};
    std::atomic<bool> quit_{false};
};

/// Wall clock [s] (steady, arbitrary origin).
double wallSeconds();

}  // namespace rfem::view
