// The worker thread: it owns the solver. It takes requests from the hand-off, compiles the
// scene into a Model, integrates it and publishes each sample as it is computed.
#pragma once

#include <thread>

#include "view/solver_handoff.hpp"

namespace rfem::view {

class SolverWorker {
public:
    explicit SolverWorker(SolverHandoff& handoff);
    ~SolverWorker();  ///< Asks the hand-off to quit and joins the thread.
    SolverWorker(const SolverWorker&) = delete;
    SolverWorker& operator=(const SolverWorker&) = delete;

private:
    void loop();
    void solve(const SolveRequest& request);

    SolverHandoff& handoff_;
    std::thread thread_;
};

/// Converts a solver sample with its full state (12n) into the viewer's form (q only).
SharedSample toViewSample(const Model& model, const Sample& sample);

}  // namespace rfem::view
