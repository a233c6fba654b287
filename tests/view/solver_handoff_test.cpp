// The viewer's hand-off between the UI thread and the solver worker. Build with
// -DRFEM_SANITIZE=thread (preset "tsan") to check it for data races.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "test_support.hpp"
#include "view_polling.hpp"
#include "view/solver_handoff.hpp"
#include "view/solver_worker.hpp"

namespace rfem::view {
namespace {

Scene spinup(const std::vector<std::string>& overrides) { return loadScene(test::scenePath("spinup.toml"), overrides); }

using test::pollUntil;

TEST(SolverHandoff, StreamsEverySampleOfARunInOrder) {
    SolverHandoff handoff;
    SolverWorker worker(handoff);
    const std::uint64_t generation = handoff.submit(spinup({"time.end=1.0", "beam.n=3"}));
    ResultsView view;
    ASSERT_TRUE(pollUntil(handoff, view, [&] { return view.phase == RunPhase::Finished; }));
    EXPECT_EQ(view.generation, generation);
    EXPECT_EQ(view.status, RunStatus::Ok) << view.message;
    ASSERT_EQ(view.samples.size(), 101u);
    for (std::size_t k = 0; k < view.samples.size(); ++k) {
        EXPECT_NEAR(view.samples[k]->t, 0.01 * static_cast<double>(k), 1e-9);
        EXPECT_EQ(view.samples[k]->q.size(), 18u);
    }
    ASSERT_NE(view.model, nullptr);
    EXPECT_EQ(view.model->rfeCount(), 3);
    EXPECT_DOUBLE_EQ(view.progress(), 1.0);
}

TEST(SolverHandoff, CancelMidRunLosesNothingAlreadyComputed) {
    SolverHandoff handoff;
    SolverWorker worker(handoff);
    handoff.submit(spinup({"beam.n=30"}));  // long enough to be cancelled mid-run
    ResultsView view;
    ASSERT_TRUE(pollUntil(handoff, view, [&] { return view.samples.size() >= 20; }));
    const std::vector<SharedSample> seenBeforeCancel = view.samples;
    handoff.cancelRun();
    ASSERT_TRUE(pollUntil(handoff, view, [&] { return view.phase == RunPhase::Finished; }));
    EXPECT_EQ(view.status, RunStatus::Cancelled);
    ASSERT_GE(view.samples.size(), seenBeforeCancel.size());
    EXPECT_LT(view.samples.size(), 3001u);
    for (std::size_t k = 0; k < seenBeforeCancel.size(); ++k)
        EXPECT_EQ(view.samples[k], seenBeforeCancel[k]) << "published samples are never replaced";
    for (std::size_t k = 0; k < view.samples.size(); ++k)
        EXPECT_NEAR(view.samples[k]->t, 0.01 * static_cast<double>(k), 1e-9) << "no gap in the samples";
}

// "stop" pressed while the request is still queued: the worker takes it with the cancel flag
// raised, so it stops at its first sample (the flag used to be cleared on take, losing the stop).
TEST(SolverHandoff, CancelWhileQueuedIsNotLost) {
    SolverHandoff handoff;  // no worker thread: this test plays the worker
    handoff.submit(spinup({"time.end=0.3", "beam.n=3"}));
    handoff.cancelRun();
    SolveRequest request;
    ASSERT_TRUE(handoff.takeRequest(request));
    EXPECT_TRUE(handoff.cancelFlag()->load());

    handoff.submit(spinup({"time.end=0.3", "beam.n=3"}));  // a new request is not cancelled
    ASSERT_TRUE(handoff.takeRequest(request));
    EXPECT_FALSE(handoff.cancelFlag()->load());
}

TEST(SolverHandoff, NewRequestSupersedesTheRunningOne) {
    SolverHandoff handoff;
    SolverWorker worker(handoff);
    Scene slow = spinup({"beam.n=30"});
    slow.title = "slow";
    handoff.submit(slow);
    ResultsView view;
    ASSERT_TRUE(pollUntil(handoff, view, [&] { return view.samples.size() >= 5; }));
    const std::uint64_t slowGeneration = view.generation;

    Scene quick = spinup({"time.end=0.5", "beam.n=3"});
    quick.title = "quick";
    const std::uint64_t quickGeneration = handoff.submit(quick);
    EXPECT_GT(quickGeneration, slowGeneration);
    ASSERT_TRUE(pollUntil(handoff, view, [&] {
        return view.generation == quickGeneration && view.phase == RunPhase::Finished;
    }));
    EXPECT_EQ(view.scene.title, "quick");
    EXPECT_EQ(view.status, RunStatus::Ok);
    EXPECT_EQ(view.samples.size(), 51u) << "no sample of the superseded run leaks in";
    EXPECT_EQ(view.latestSubmitted, quickGeneration);
}

TEST(SolverHandoff, BurstOfRequestsEndsWithTheNewest) {
    SolverHandoff handoff;
    SolverWorker worker(handoff);
    std::uint64_t last = 0;
    for (int k = 1; k <= 5; ++k) {
        Scene s = spinup({"time.end=0.3", "beam.n=3"});
        s.title = "request " + std::to_string(k);
        last = handoff.submit(s);
    }
    ResultsView view;
    ASSERT_TRUE(pollUntil(handoff, view, [&] { return view.generation == last && view.phase == RunPhase::Finished; }));
    EXPECT_EQ(view.scene.title, "request 5");
    EXPECT_EQ(view.samples.size(), 31u);
}

TEST(SolverHandoff, InvalidSceneIsReportedNotThrown) {
    SolverHandoff handoff;
    SolverWorker worker(handoff);
    Scene bad = spinup({"time.end=0.3"});
    bad.model.segments.clear();  // a link without segments cannot be divided
    handoff.submit(bad);
    ResultsView view;
    ASSERT_TRUE(pollUntil(handoff, view, [&] { return view.phase == RunPhase::Invalid; }));
    EXPECT_FALSE(view.message.empty());
    EXPECT_TRUE(view.samples.empty());
}

TEST(SolverHandoff, QuitStopsARunningWorkerPromptly) {
    SolverHandoff handoff;
    auto worker = std::make_unique<SolverWorker>(handoff);
    handoff.submit(spinup({"beam.n=30"}));
    ResultsView view;
    ASSERT_TRUE(pollUntil(handoff, view, [&] { return view.samples.size() >= 2; }));
    const auto start = std::chrono::steady_clock::now();
    worker.reset();  // requests quit and joins
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
    EXPECT_TRUE(handoff.quitRequested());
}

}  // namespace
}  // namespace rfem::view
