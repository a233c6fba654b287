// Waiting as the viewer's UI thread does: once per "frame", it takes what the solver thread
// published, until a condition holds (shared by the viewer's logic tests).
#pragma once

#include <chrono>
#include <thread>

#include "view/solver_handoff.hpp"

namespace rfem::test {

/// Copies new results into `results` every `frame` until `done()` holds (true) or `seconds` pass
/// (false).
template <class Done>
bool pollUntil(view::SolverHandoff& handoff, view::ResultsView& results, Done done, double seconds = 120.0,
               std::chrono::microseconds frame = std::chrono::milliseconds(2)) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
        handoff.copyNewResults(results);
        if (done()) return true;
        std::this_thread::sleep_for(frame);
    }
    return false;
}

/// state.pullResults() (a view::ViewerState) once per 2-ms frame until `done()` holds (true) or
/// 60 000 frames pass.
template <class State, class Done>
bool pullUntil(State& state, Done done) {
    for (int frame = 0; frame < 60000; ++frame) {
        state.pullResults();
        if (done()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return false;
}

}  // namespace rfem::test
