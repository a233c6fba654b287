// The runs kept beside the current one (app/view/run_overlays.hpp): adding and removing runs
// keeps each curve with its own run's data and colour; a diverged run is marked where it
// diverged; "again at 2n" keeps the run it refines.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <set>
#include <thread>

#include "test_support.hpp"
#include "view_polling.hpp"
#include "view/run_overlays.hpp"
#include "view/solver_worker.hpp"
#include "view/viewer_state.hpp"

namespace rfem::view {
namespace {

/// A finished run of n RFEs whose traces are recognisable: U2 = n·t, U3 = −n, θ = sin(n t), U = 0.
void makeRun(int n, ResultsView& results, TraceColumns& traces) {
    results = ResultsView{};
    results.generation = static_cast<std::uint64_t>(n);
    results.phase = RunPhase::Finished;
    results.scene.model.n = n;
    traces.clear();
    for (int k = 0; k <= 10; ++k) {
        ViewSample s;
        s.t = 0.1 * k;
        s.tip.U2 = n * s.t;
        s.tip.U3 = -n;
        s.tip.theta = std::sin(n * s.t);
        s.tip.U = 0.0;
        traces.append(s);
    }
}

void keepRun(RunOverlays& overlays, int n, bool pinned) {
    ResultsView results;
    TraceColumns traces;
    makeRun(n, results, traces);
    overlays.keep(std::move(results), std::move(traces), pinned);
}

/// Every curve shows its own run's data (recognised by U2 = n·t at t = 1) in its run's colour,
/// and no two curves share a colour.
void expectConsistent(const RunOverlays& overlays, const std::vector<int>& expectedN) {
    const std::vector<OverlayCurve> curves = overlayCurves(overlays, &TraceColumns::U2);
    ASSERT_EQ(curves.size(), expectedN.size());
    std::set<std::vector<float>> colours;
    std::size_t shown = 0;
    for (const KeptRun& run : overlays.runs()) {
        if (!run.shown) continue;
        const OverlayCurve& c = curves[shown];
        const int n = expectedN[shown++];
        EXPECT_EQ(c.label, runLabel(run.results.scene));
        EXPECT_EQ(run.results.scene.model.n, n);
        ASSERT_EQ(c.count, 11u);
        EXPECT_DOUBLE_EQ(c.t[10], 1.0);
        EXPECT_DOUBLE_EQ(c.y[10], n * 1.0) << "the curve of n = " << n << " shows another run's data";
        EXPECT_EQ(c.color, overlayColor(run.colorSlot));
        colours.insert({c.color[0], c.color[1], c.color[2]});
    }
    EXPECT_EQ(colours.size(), curves.size()) << "two shown runs share a colour";
}

TEST(RunOverlays, AddingAndRemovingRunsKeepsDataAndColoursTogether) {
    RunOverlays overlays;
    for (int n : {3, 6, 12, 24}) keepRun(overlays, n, true);
    expectConsistent(overlays, {3, 6, 12, 24});
    const Eigen::Vector4f colourOf12 = overlayColor(overlays.runs()[2].colorSlot);

    overlays.remove(1);  // n = 6
    expectConsistent(overlays, {3, 12, 24});
    EXPECT_EQ(overlayColor(overlays.runs()[1].colorSlot), colourOf12) << "removing a run recoloured another";

    keepRun(overlays, 48, true);  // takes the freed colour, not one in use
    expectConsistent(overlays, {3, 12, 24, 48});
    EXPECT_EQ(overlays.runs().back().colorSlot, 1);

    overlays.runs()[0].shown = false;  // hidden: not drawn, the others unchanged
    expectConsistent(overlays, {12, 24, 48});
    overlays.runs()[0].shown = true;

    overlays.remove(99);  // out of range: nothing happens
    expectConsistent(overlays, {3, 12, 24, 48});
}

TEST(RunOverlays, TheFormerRunIsReplacedAndPinnedRunsStay) {
    RunOverlays overlays;
    keepRun(overlays, 3, true);
    keepRun(overlays, 6, false);
    keepRun(overlays, 12, false);  // an edit after an edit: replaces the former run
    expectConsistent(overlays, {3, 12});
    EXPECT_FALSE(overlays.runs()[1].pinned);

    ResultsView empty;  // a run cancelled before its second sample is not worth keeping
    overlays.keep(empty, TraceColumns{}, true);
    EXPECT_EQ(overlays.runs().size(), 2u);

    for (int n = 1; n <= 12; ++n) keepRun(overlays, 100 + n, true);  // beyond the colours: the oldest go
    ASSERT_EQ(overlays.runs().size(), static_cast<std::size_t>(RunOverlays::kColorSlots));
    std::vector<int> expected;
    for (int n = 13 - RunOverlays::kColorSlots; n <= 12; ++n) expected.push_back(100 + n);
    expectConsistent(overlays, expected);
}

TEST(RunOverlays, PeaksAreTheLargestMagnitudes) {
    ResultsView results;
    TraceColumns traces;
    makeRun(7, results, traces);
    const RunPeaks p = peaksOf(traces);
    double theta = 0.0;  // independently: sin(7 t) on t = 0, 0.1, …, 1
    for (int k = 0; k <= 10; ++k) theta = std::max(theta, std::abs(std::sin(0.7 * k)));
    EXPECT_DOUBLE_EQ(p.U2, 7.0);
    EXPECT_DOUBLE_EQ(p.U3, 7.0);
    EXPECT_DOUBLE_EQ(p.theta, theta);
    EXPECT_DOUBLE_EQ(p.U, 0.0);
}

using test::pullUntil;

bool finished(const ViewerState& state, std::uint64_t generation) {
    return state.results.generation == generation && state.results.phase == RunPhase::Finished;
}

TEST(RunOverlays, ADivergedOverlayIsMarkedAtItsDivergenceTime) {
    SolverHandoff handoff;
    SolverWorker worker(handoff);
    ViewerState state;
    state.handoff = &handoff;
    // WII with the linear variant: no centrifugal stiffening, diverges near t = 10.4 s
    state.editedScene = loadScene(test::scenePath("spinup.toml"), {"model.variant=linear", "time.end=12"});
    state.submitEditedScene();
    ASSERT_TRUE(pullUntil(state, [&] { return finished(state, 1); }));
    ASSERT_EQ(state.results.status, RunStatus::Diverged) << state.results.message;

    state.editedScene.model.variant = Variant::Nonlinear;  // the same maneuver with stiffening
    state.submitEditedScene();
    ASSERT_TRUE(pullUntil(state, [&] { return finished(state, 2); }));
    EXPECT_EQ(state.results.status, RunStatus::Ok) << state.results.message;

    ASSERT_EQ(state.overlays.runs().size(), 1u);
    const KeptRun& linear = state.overlays.runs()[0];
    EXPECT_EQ(linear.results.scene.model.variant, Variant::Linear);
    ASSERT_TRUE(linear.failure.failed);
    // the solver's own words name the output time at which it found the divergence
    // (parsed by hand: std::regex trips GCC 12's maybe-uninitialized in the -O1 ASan build)
    const std::string& message = linear.failure.message;
    const size_t diverged = message.find("diverged ("), at = message.find(") at t = ", diverged);
    ASSERT_TRUE(diverged != std::string::npos && at != std::string::npos) << message;
    const double reported = std::stod(message.substr(at + 9));
    EXPECT_NEAR(linear.failure.time, reported, 1e-9);
    EXPECT_GT(reported, 9.0);
    EXPECT_LT(reported, 12.0);
    EXPECT_LT(linear.traces.t.back(), linear.failure.time) << "the mark is after the last good sample";
    EXPECT_NEAR(linear.traces.t.back() + state.editedScene.time.outputInterval, linear.failure.time, 1e-9);

    for (auto column : {&TraceColumns::U2, &TraceColumns::U3, &TraceColumns::theta, &TraceColumns::U}) {
        const std::vector<OverlayCurve> curves = overlayCurves(state.overlays, column);
        ASSERT_EQ(curves.size(), 1u);
        ASSERT_NE(curves[0].failure, nullptr) << "every chart marks the diverged run";
        EXPECT_DOUBLE_EQ(curves[0].failure->time, linear.failure.time);
    }
    const std::string note = failureNote(linear.failure);
    EXPECT_NE(note.find("diverged at t = "), std::string::npos) << note;
    EXPECT_NE(note.find("physical instability"), std::string::npos) << note;
    EXPECT_FALSE(failureOf(state.results).failed) << "the nonlinear run reached its end";
    EXPECT_GT(linear.peaks.U2, 10.0 * peaksOf(state.traces).U2) << "the diverging run's peak is the runaway";
}

TEST(RunOverlays, AgainAt2nKeepsTheRunItRefines) {
    SolverHandoff handoff;
    SolverWorker worker(handoff);
    ViewerState state;
    state.handoff = &handoff;
    state.editedScene = loadScene(test::scenePath("spinup.toml"), {"time.end=0.5", "beam.n=3"});
    state.submitEditedScene();
    ASSERT_TRUE(pullUntil(state, [&] { return finished(state, 1); }));
    state.submitRefinedRun();
    ASSERT_TRUE(pullUntil(state, [&] { return finished(state, 2); }));
    state.submitRefinedRun();
    ASSERT_TRUE(pullUntil(state, [&] { return finished(state, 3); }));
    EXPECT_EQ(state.results.scene.model.n, 12);
    ASSERT_EQ(state.overlays.runs().size(), 2u);
    EXPECT_EQ(state.overlays.runs()[0].results.scene.model.n, 3);
    EXPECT_EQ(state.overlays.runs()[1].results.scene.model.n, 6);
    EXPECT_TRUE(state.overlays.runs()[0].pinned && state.overlays.runs()[1].pinned);

    state.editedScene.model.base.joints.at(1).profile.rate = 3.0;  // an ordinary edit: n = 12 is the former run
    state.submitEditedScene();
    ASSERT_TRUE(pullUntil(state, [&] { return finished(state, 4); }));
    ASSERT_EQ(state.overlays.runs().size(), 3u);
    EXPECT_EQ(state.overlays.runs()[2].results.scene.model.n, 12);
    EXPECT_FALSE(state.overlays.runs()[2].pinned);
    state.editedScene.model.n = 0;  // rigid: nothing to refine, nothing submitted
    const std::uint64_t before = state.results.latestSubmitted;
    state.submitRefinedRun();
    state.pullResults();
    EXPECT_EQ(state.editedScene.model.n, 0);
    EXPECT_EQ(state.results.latestSubmitted, before);
    EXPECT_FALSE(state.keepCurrentRun);
    std::set<int> slots;
    for (const KeptRun& r : state.overlays.runs()) slots.insert(r.colorSlot);
    EXPECT_EQ(slots.size(), 3u);
}

}  // namespace
}  // namespace rfem::view
