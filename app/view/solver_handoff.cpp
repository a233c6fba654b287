#include "view/solver_handoff.hpp"

#include <algorithm>
#include <chrono>

namespace rfem::view {

double wallSeconds() {
    using Clock = std::chrono::steady_clock;
    return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

std::string runPhaseName(RunPhase phase) {
    switch (phase) {
        case RunPhase::Idle: return "idle";
        case RunPhase::Queued: return "queued";
        case RunPhase::Running: return "running";
        case RunPhase::Finished: return "finished";
        case RunPhase::Invalid: return "invalid";
    }
    return "?";
}

double ResultsView::progress() const {
    if (phase == RunPhase::Finished) return 1.0;
    const double end = endTime();
    if (!(end > 0.0)) return 0.0;
    return std::clamp(frontTime() / end, 0.0, 1.0);
}

std::uint64_t SolverHandoff::submit(const Scene& scene) {
    std::uint64_t generation;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        generation = ++lastGeneration_;
        pending_ = SolveRequest{generation, scene};  // an unstarted older request is dropped
        pendingCancelled_ = false;
        cancel_.store(true);                         // and a running one stops
    }
    wake_.notify_all();
    return generation;
}

std::size_t SolverHandoff::copyNewResults(ResultsView& view) {
    std::lock_guard<std::mutex> lock(mutex_);
    view.latestSubmitted = lastGeneration_;
    if (run_.generation == 0) return 0;
    if (view.generation != run_.generation) {
        view = ResultsView{};
        view.generation = run_.generation;
        view.latestSubmitted = lastGeneration_;
        view.scene = run_.scene;
    }
    view.model = run_.model;  // set once the run starts
    view.figures = run_.figures;
    const std::size_t before = view.samples.size();
    view.samples.insert(view.samples.end(), run_.samples.begin() + static_cast<long>(before),
                        run_.samples.end());
    view.phase = run_.phase;
    view.status = run_.status;
    view.message = run_.message;
    view.stats = run_.stats;
    const double end = run_.endWallSeconds >= 0.0 ? run_.endWallSeconds : wallSeconds();
    view.wallSeconds = run_.phase == RunPhase::Running || run_.phase == RunPhase::Finished
                           ? end - run_.startWallSeconds
                           : 0.0;
    return view.samples.size() - before;
}

void SolverHandoff::cancelRun() {
    std::lock_guard<std::mutex> lock(mutex_);
    // takeRequest() clears the flag for each new run: a request still queued must keep it
    pendingCancelled_ = pending_.has_value();
    cancel_.store(true);
}

void SolverHandoff::requestQuit() {
    quit_.store(true);
    cancel_.store(true);
    { std::lock_guard<std::mutex> lock(mutex_); }  // a worker between its check and wait sees quit_
    wake_.notify_all();
}

bool SolverHandoff::takeRequest(SolveRequest& out) {
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait(lock, [&] { return quit_.load() || pending_.has_value(); });
    if (quit_.load()) return false;
    out = std::move(*pending_);
    pending_.reset();
    cancel_.store(pendingCancelled_);  // under the lock: a submit() or cancelRun() after this
    pendingCancelled_ = false;         // point cancels the new run
    run_ = PublishedRun{};
    run_.generation = out.generation;
    run_.phase = RunPhase::Queued;
    run_.scene = out.scene;
    return true;
}

void SolverHandoff::startRun(std::uint64_t generation, std::shared_ptr<const Model> model,
                             const Scene& scene, const ModelFigures& figures) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (run_.generation != generation) return;
    run_.model = std::move(model);
    run_.scene = scene;
    run_.figures = figures;
    run_.phase = RunPhase::Running;
    run_.startWallSeconds = wallSeconds();
}

void SolverHandoff::publishSample(std::uint64_t generation, SharedSample sample) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (run_.generation != generation) return;
    run_.samples.push_back(std::move(sample));
}

void SolverHandoff::finishRun(std::uint64_t generation, RunStatus status, const std::string& message,
                              const RunStats& stats) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (run_.generation != generation) return;
    run_.phase = RunPhase::Finished;
    run_.status = status;
    run_.message = message;
    run_.stats = stats;
    run_.endWallSeconds = wallSeconds();
}

void SolverHandoff::rejectRun(std::uint64_t generation, const Scene& scene, const std::string& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (run_.generation != generation) return;
    run_.scene = scene;
    run_.phase = RunPhase::Invalid;
    run_.message = message;
    run_.endWallSeconds = wallSeconds();
}

}  // namespace rfem::view
