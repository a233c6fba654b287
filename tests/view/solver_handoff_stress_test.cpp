// Cancelling runs of the viewer's hand-off at random moments, 100 times each: against a scripted
// worker that records exactly what it reported, and against the real solver worker. A cancel
// must never deadlock (a watchdog aborts the test instead of letting it hang), never leak (the
// asan build checks) and never lose a sample already reported: after the cancel the consumer
// sees every one of them, in order, without gaps or duplicates. The TSan build runs these too.
// The moments come from a seeded RNG; RFEM_STRESS_SEED=<seed> replays a failure.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <random>
#include <string>
#include <thread>

#include "test_support.hpp"
#include "view_polling.hpp"
#include "view/solver_handoff.hpp"
#include "view/solver_worker.hpp"

namespace rfem::view {
namespace {

constexpr int kCancels = 100;
constexpr double kSecondsPerCancel = 10.0;  // far above a cancel's latency, even under TSan
constexpr double kSecondsPerTest = 120.0;   // the watchdog's bound on the whole test

std::uint32_t stressSeed() {
    if (const char* s = std::getenv("RFEM_STRESS_SEED")) return static_cast<std::uint32_t>(std::stoul(s));
    return 20240613u;
}

/// Aborts the process with `what` if it is not disarmed (destroyed) within `seconds`: a
/// deadlocked hand-off fails the test at once instead of hanging until ctest's timeout.
class Watchdog {
public:
    Watchdog(double seconds, std::string what) : what_(std::move(what)), thread_([this, seconds] {
        std::unique_lock<std::mutex> lock(mutex_);
        if (!wake_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return disarmed_; })) {
            std::fprintf(stderr, "watchdog: %s did not finish within %.0f s (deadlock?)\n", what_.c_str(), seconds);
            std::abort();
        }
    }) {}
    ~Watchdog() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            disarmed_ = true;
        }
        wake_.notify_all();
        thread_.join();
    }
    Watchdog(const Watchdog&) = delete;
    Watchdog& operator=(const Watchdog&) = delete;

private:
    std::string what_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool disarmed_ = false;
    std::thread thread_;  // last: starts once the members it uses exist
};

// polls as the UI does, but every 200 µs: the cancels land between more of the published samples
constexpr std::chrono::microseconds kStressFrame{200};
using test::pollUntil;

/// Waits a random moment after a submit: none at all (the request is likely still queued), a
/// few microseconds (the worker is starting it), or a random time while the UI polls, so that
/// the cancel lands before, between and after published samples.
void waitRandomMoment(std::mt19937& rng, SolverHandoff& handoff, ResultsView& view) {
    const int kind = std::uniform_int_distribution<int>(0, 3)(rng);
    if (kind == 0) return;
    if (kind == 1) {
        std::this_thread::sleep_for(std::chrono::microseconds(std::uniform_int_distribution<int>(1, 300)(rng)));
        return;
    }
    const auto until =
        std::chrono::steady_clock::now() + std::chrono::microseconds(std::uniform_int_distribution<int>(100, 30000)(rng));
    while (std::chrono::steady_clock::now() < until) {
        handoff.copyNewResults(view);
        std::this_thread::sleep_for(std::chrono::microseconds(std::uniform_int_distribution<int>(0, 2000)(rng)));
    }
}

/// The samples of one run, as the consumer holds them, are exactly t = 0, dt, 2 dt, … .
::testing::AssertionResult contiguousFromZero(const std::vector<SharedSample>& samples, double dt) {
    for (std::size_t k = 0; k < samples.size(); ++k)
        if (!(std::abs(samples[k]->t - dt * static_cast<double>(k)) <= 1e-9))
            return ::testing::AssertionFailure() << "sample " << k << " has t = " << samples[k]->t << ", expected "
                                                 << dt * static_cast<double>(k) << " (a gap or a duplicate)";
    return ::testing::AssertionSuccess();
}

// ---------------------------------------------------------------------------------------------
// A scripted worker: the hand-off's worker side as SolverWorker uses it, publishing samples
// t = 0, 1, 2, … as fast as it can and polling the cancel flag between them as integrate()
// does. It counts, per run, the samples whose publishSample() has returned.

class ScriptedWorker {
public:
    static constexpr std::size_t kSamplesPerRun = 1'000'000;  // a cancel always comes first

    explicit ScriptedWorker(SolverHandoff& handoff) : handoff_(handoff), thread_([this] { loop(); }) {}
    ~ScriptedWorker() {
        handoff_.requestQuit();
        thread_.join();
    }
    ScriptedWorker(const ScriptedWorker&) = delete;
    ScriptedWorker& operator=(const ScriptedWorker&) = delete;

    /// Samples of run `generation` reported so far (0 for another run).
    std::size_t reported(std::uint64_t generation) const {
        std::lock_guard<std::mutex> lock(mutex_);
        return generation == generation_ ? reported_ : 0;
    }

private:
    void loop() {
        SolveRequest request;
        while (handoff_.takeRequest(request)) {
            {
                std::lock_guard<std::mutex> lock(mutex_);
                generation_ = request.generation;
                reported_ = 0;
            }
            handoff_.startRun(request.generation, nullptr, request.scene);
            RunStatus status = RunStatus::Ok;
            for (std::size_t k = 0; k < kSamplesPerRun; ++k) {
                if (k > 0 && handoff_.cancelFlag()->load()) {  // like integrate(): sample 0 always comes
                    status = RunStatus::Cancelled;
                    break;
                }
                auto sample = std::make_shared<ViewSample>();
                sample->t = static_cast<double>(k);
                handoff_.publishSample(request.generation, sample);
                std::lock_guard<std::mutex> lock(mutex_);
                ++reported_;
            }
            handoff_.finishRun(request.generation, status, "", RunStats{});
        }
    }

    SolverHandoff& handoff_;
    mutable std::mutex mutex_;
    std::uint64_t generation_ = 0;
    std::size_t reported_ = 0;
    std::thread thread_;  // last: starts once the members it uses exist
};

TEST(SolverHandoffStress, RandomCancelsLoseNoReportedSample) {
    const std::uint32_t seed = stressSeed();
    SCOPED_TRACE("RFEM_STRESS_SEED=" + std::to_string(seed));
    std::mt19937 rng(seed);
    const Watchdog watchdog(kSecondsPerTest, "100 cancels of the scripted worker, seed " + std::to_string(seed));
    SolverHandoff handoff;
    ScriptedWorker worker(handoff);
    for (int i = 0; i < kCancels; ++i) {
        SCOPED_TRACE("cancel " + std::to_string(i));
        ResultsView view;
        const std::uint64_t generation = handoff.submit(Scene{});
        waitRandomMoment(rng, handoff, view);
        const std::size_t reportedBeforeCancel = worker.reported(generation);
        handoff.cancelRun();
        ASSERT_TRUE(pollUntil(handoff, view, [&] { return view.generation == generation && view.phase == RunPhase::Finished; },
                              kSecondsPerCancel, kStressFrame))
            << "the cancelled run never finished";
        ASSERT_EQ(statusName(view.status), statusName(RunStatus::Cancelled)) << "the cancel was lost";
        EXPECT_GE(view.samples.size(), reportedBeforeCancel) << "a sample reported before the cancel is gone";
        EXPECT_EQ(view.samples.size(), worker.reported(generation)) << "what the worker reported is what the UI sees";
        ASSERT_TRUE(contiguousFromZero(view.samples, 1.0));
    }
}

// ---------------------------------------------------------------------------------------------
// The real worker: SolverWorker compiles the scene and runs integrate() with the hand-off's
// cancel flag. A small model with a long end time, so that every cancel stops a run mid-way.

TEST(SolverHandoffStress, RandomCancelsOfTheSolverWorkerLoseNoSample) {
    const std::uint32_t seed = stressSeed();
    SCOPED_TRACE("RFEM_STRESS_SEED=" + std::to_string(seed));
    std::mt19937 rng(seed);
    const Scene scene = loadScene(test::scenePath("spinup.toml"), {"beam.n=1", "time.end=1000"});
    const double dt = scene.time.outputInterval;
    const Watchdog watchdog(kSecondsPerTest, "100 cancels of the solver worker, seed " + std::to_string(seed));
    SolverHandoff handoff;
    SolverWorker worker(handoff);
    for (int i = 0; i < kCancels; ++i) {
        SCOPED_TRACE("cancel " + std::to_string(i));
        ResultsView view;
        const std::uint64_t generation = handoff.submit(scene);
        waitRandomMoment(rng, handoff, view);
        handoff.copyNewResults(view);
        const std::vector<SharedSample> seenBeforeCancel = view.generation == generation ? view.samples
                                                                                         : std::vector<SharedSample>{};
        handoff.cancelRun();
        ASSERT_TRUE(pollUntil(handoff, view, [&] { return view.generation == generation && view.phase == RunPhase::Finished; },
                              kSecondsPerCancel, kStressFrame))
            << "the cancelled run never finished";
        ASSERT_EQ(statusName(view.status), statusName(RunStatus::Cancelled)) << "the cancel was lost";
        ASSERT_GE(view.samples.size(), std::max<std::size_t>(seenBeforeCancel.size(), 1)) << "samples were lost";
        for (std::size_t k = 0; k < seenBeforeCancel.size(); ++k)
            ASSERT_EQ(view.samples[k], seenBeforeCancel[k]) << "sample " << k << " was replaced";
        ASSERT_TRUE(contiguousFromZero(view.samples, dt));
    }
}

}  // namespace
}  // namespace rfem::view
