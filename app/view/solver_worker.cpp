#include "view/solver_worker.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <exception>

namespace rfem::view {

SolverWorker::SolverWorker(SolverHandoff& handoff) : handoff_(handoff), thread_([this] { loop(); }) {}

SolverWorker::~SolverWorker() {
    handoff_.requestQuit();
    if (thread_.joinable()) thread_.join();
}

void SolverWorker::loop() {
    // The UI must stay smooth while a large model is solved on few cores: the worker runs at
    // a lower priority (Linux: the nice value is per thread). Failure only costs smoothness.
    (void)setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
    SolveRequest request;
    while (handoff_.takeRequest(request)) solve(request);
}

SharedSample toViewSample(const Model& model, const Sample& sample) {
    auto out = std::make_shared<ViewSample>();
    out->t = sample.t;
    out->tip = sample.tip;
    out->energy = sample.energy;
    const int n = model.rfeCount();
    if (sample.y.size() == static_cast<std::size_t>(12 * n)) {
        out->q.resize(static_cast<std::size_t>(6 * n));
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < 6; ++j) out->q[6 * i + j] = sample.y[12 * i + j];  // y = [q_i, q̇_i]…
    }
    return out;
}

void SolverWorker::solve(const SolveRequest& request) {
    std::shared_ptr<const Model> model;
    try {
        model = std::make_shared<const Model>(request.scene.model);
    } catch (const std::exception& e) {
        handoff_.rejectRun(request.generation, request.scene, e.what());
        return;
    }
    // the model panel's figures cost a few solves: done here, off the UI thread
    const ModelFigures figures = computeModelFigures(*model, request.scene);
    handoff_.startRun(request.generation, model, request.scene, figures);

    RunControl control;
    control.keepStates = true;  // the viewer draws the deformed link from q
    control.cancel = handoff_.cancelFlag();
    control.onSample = [&](const Sample& s) {
        handoff_.publishSample(request.generation, toViewSample(*model, s));
    };
    try {
        RunResult result = integrate(*model, request.scene.solver, request.scene.time, control);
        handoff_.finishRun(request.generation, result.status, result.message, result.stats);
    } catch (const std::exception& e) {
        handoff_.finishRun(request.generation, RunStatus::Failed, e.what(), RunStats{});
    }
}

}  // namespace rfem::view
