// Playback over streaming results and the model panel's checks.
#include <gtest/gtest.h>

#include "test_support.hpp"
#include "view_polling.hpp"
#include "view/model_checks.hpp"
#include "view/playback.hpp"
#include "view/solver_worker.hpp"
#include "view/viewer_state.hpp"

#include <chrono>
#include <thread>

namespace rfem::view {
namespace {

std::vector<SharedSample> samplesAt(const std::vector<double>& times) {
    std::vector<SharedSample> out;
    for (double t : times) {
        auto s = std::make_shared<ViewSample>();
        s->t = t;
        out.push_back(s);
    }
    return out;
}

TEST(Playback, FollowsTheComputedFrontWhileTheSolverRuns) {
    Playback p;
    p.advance(0.5, 0.2, 30.0, false);
    EXPECT_DOUBLE_EQ(p.time, 0.2) << "waits at the front";
    EXPECT_TRUE(p.playing) << "and keeps playing as results stream in";
    p.advance(0.1, 1.0, 30.0, false);
    EXPECT_DOUBLE_EQ(p.time, 0.3);
}

TEST(Playback, StopsOrLoopsAtTheEndOfAFinishedRun) {
    Playback p;
    p.time = 29.9;
    p.advance(1.0, 30.0, 30.0, true);
    EXPECT_DOUBLE_EQ(p.time, 30.0);
    EXPECT_FALSE(p.playing);
    Playback looping;
    looping.loop = true;
    looping.time = 30.0;
    looping.advance(0.1, 30.0, 30.0, true);
    EXPECT_DOUBLE_EQ(looping.time, 0.0);
    EXPECT_TRUE(looping.playing);
}

TEST(Playback, SpeedStepAndScrub) {
    Playback p;
    p.speed = 4.0;
    p.advance(0.25, 30.0, 30.0, false);
    EXPECT_DOUBLE_EQ(p.time, 1.0);
    p.step(3, 0.01, 30.0);
    EXPECT_FALSE(p.playing);
    EXPECT_NEAR(p.time, 1.03, 1e-12);
    p.scrub(50.0, 12.0);
    EXPECT_DOUBLE_EQ(p.time, 12.0) << "cannot scrub past the computed front";
    p.advance(1.0, 30.0, 30.0, false);
    EXPECT_DOUBLE_EQ(p.time, 12.0) << "paused";
}

TEST(Playback, SampleIndexAtTime) {
    const auto s = samplesAt({0.0, 0.01, 0.02, 0.03});
    EXPECT_EQ(sampleIndexAt(s, -1.0), 0u);
    EXPECT_EQ(sampleIndexAt(s, 0.0), 0u);
    EXPECT_EQ(sampleIndexAt(s, 0.015), 1u);
    EXPECT_EQ(sampleIndexAt(s, 0.02), 2u);
    EXPECT_EQ(sampleIndexAt(s, 9.0), 3u);
    EXPECT_EQ(sampleIndexAt({}, 1.0), 0u);
}

TEST(ModelChecks, FiguresOfThePaperLink) {
    const Scene scene = loadScene(test::scenePath("spinup.toml"));
    const Model model(scene.model);
    const ModelFigures f = computeModelFigures(model, scene);
    EXPECT_EQ(f.dofs, 36);
    EXPECT_GT(f.omegaMax, f.omegaFirst);
    EXPECT_GT(f.omegaFirst, 0.1);
    EXPECT_LT(f.omegaFirst, 20.0) << "a slender 8 m aluminium link bends slowly";
    EXPECT_DOUBLE_EQ(f.rk4Limit, rk4StabilityLimit(f.omegaMax));
    EXPECT_NEAR(f.peakJointRate, 6.0, 1e-6);
}

// The step the model panel proposes when the method changes from `previous` (rfem::proposeStep
// with the panel's figures).
double stepForMethod(const Scene& scene, const std::string& previous, const ModelFigures& f) {
    return proposeStep(scene.solver, test::methodNamed(previous), scene.time, {f.omegaFirst, f.omegaMax});
}

// Switching methods in the panel on the spin-up (written for gauss6's 40 ms steps): each method
// gets a dt that the solver accepts and that runs, and a valid dt is kept.
TEST(MethodStep, EachMethodGetsAStepItCanRun) {
    Scene scene = loadScene(test::scenePath("spinup.toml"), {"time.end=0.3"});
    const Model model(scene.model);
    const ModelFigures f = computeModelFigures(model, scene);
    const double interval = scene.time.outputInterval;
    std::string previous = methodName(scene.solver.method);
    for (const std::string method : {"newmark", "rk4", "gauss6", "rk4", "radau5", "newmark", "dopri5", "gauss6"}) {
        scene.solver.method = test::methodNamed(method);
        scene.solver.dt = stepForMethod(scene, previous, f);
        previous = method;
        if (method == "rk4") {
            EXPECT_LT(scene.solver.dt, rk4StabilityLimit(f.omegaMax));
            EXPECT_GT(scene.solver.dt, 0.5 * rk4StabilityLimit(f.omegaMax)) << "not needlessly short";
        } else if (method == "newmark") {
            EXPECT_LE(scene.solver.dt, interval);
        } else if (method == "gauss6" || method == "radau5") {
            EXPECT_NEAR(scene.solver.dt, 2.0 * M_PI / f.omegaFirst / kCollocationStepsPerPeriod, 1e-12);
            EXPECT_GT(scene.solver.dt, interval) << "their long step";
        }
        const RunResult r = integrate(model, scene.solver, scene.time);
        EXPECT_EQ(r.status, RunStatus::Ok) << method << " dt = " << scene.solver.dt << ": " << r.message;
    }
}

TEST(MethodStep, AValidStepIsKept) {
    Scene scene = loadScene(test::scenePath("spinup.toml"), {"solver.method=newmark", "solver.dt=2e-4"});
    const ModelFigures f = computeModelFigures(Model(scene.model), scene);
    scene.solver.method = Method::Rk4;
    EXPECT_EQ(stepForMethod(scene, "newmark", f), 2e-4);  // below rk4's limit of 3.8e-4 s
    scene.solver.dt = 1e-3;
    EXPECT_NEAR(stepForMethod(scene, "newmark", f), kExplicitStepFraction * rk4StabilityLimit(f.omegaMax), 1e-15);
    scene.solver.method = Method::Newmark;
    EXPECT_EQ(stepForMethod(scene, "rk4", f), 1e-3);
    scene.solver.method = Method::Radau5;
    scene.solver.dt = 0.07;
    EXPECT_EQ(stepForMethod(scene, "gauss6", f), 0.07);
    scene.solver.method = Method::CvodeBdf;
    EXPECT_EQ(stepForMethod(scene, "radau5", f), 0.07) << "unused by adaptive methods: left as it is";
}

TEST(ModelChecks, LowestFrequencyMatchesADenseEigenSolve) {
    const Scene scene = loadScene(test::scenePath("spinup.toml"), {"beam.n=3"});
    const Model model(scene.model);
    const int nd = model.dofs();
    Eigen::MatrixXd K(nd, nd);
    Eigen::VectorXd e(nd), f(nd);
    for (int j = 0; j < nd; ++j) {
        e.setZero();
        e[j] = 1e-12;
        model.elasticForces(e.data(), f.data());
        K.col(j) = f / 1e-12;
    }
    Eigen::VectorXd m(nd);
    for (int i = 0; i < 3; ++i) {
        const RigidElement& el = model.division().elements[i + 1];
        const double Mi[6] = {el.m, el.m, el.m, el.h2 + el.h3, el.h1 + el.h3, el.h1 + el.h2};
        for (int j = 0; j < 6; ++j) m[6 * i + j] = Mi[j];
    }
    const Eigen::VectorXd s = m.cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd A = s.asDiagonal() * (0.5 * (K + K.transpose())) * s.asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A);
    EXPECT_NEAR(lowestFrequency(model), std::sqrt(eig.eigenvalues()[0]), 1e-4 * std::sqrt(eig.eigenvalues()[0]));
}

TEST(ModelChecks, WarningsForTheLinearVariantAndLargeRotations) {
    Scene scene = loadScene(test::scenePath("spinup.toml"));
    const Model model(scene.model);
    const ModelFigures f = computeModelFigures(model, scene);
    EXPECT_TRUE(modelWarnings(scene, f, 0.01).empty()) << "nonlinear, small rotations";
    scene.model.variant = Variant::Linear;
    ASSERT_EQ(modelWarnings(scene, f, 0.01).size(), 1u);
    EXPECT_NE(modelWarnings(scene, f, 0.01)[0].find("linear variant"), std::string::npos);
    EXPECT_EQ(modelWarnings(scene, f, 0.3).size(), 2u);
    scene.model.variant = Variant::Nonlinear;
    scene.solver.method = Method::Rk4;
    scene.solver.dt = 10.0 * f.rk4Limit;
    ASSERT_EQ(modelWarnings(scene, f, 0.0).size(), 1u);
    EXPECT_NE(modelWarnings(scene, f, 0.0)[0].find("stability limit"), std::string::npos);
}

TEST(ModelChecks, LargeRotationsPointSmallAngleVariantsToTheExactOne) {
    Scene scene = loadScene(test::scenePath("spinup.toml"));
    const ModelFigures f = computeModelFigures(Model(scene.model), scene);
    const std::vector<std::string> nonlinear = modelWarnings(scene, f, 0.35);
    ASSERT_EQ(nonlinear.size(), 1u);
    EXPECT_NE(nonlinear[0].find("small-angle"), std::string::npos) << nonlinear[0];
    EXPECT_NE(nonlinear[0].find("2.04 %"), std::string::npos) << "φ²/6 at 0.35 rad: " << nonlinear[0];
    EXPECT_NE(nonlinear[0].find("exact"), std::string::npos) << nonlinear[0];
    EXPECT_TRUE(modelWarnings(scene, f, kSmallAngleLimit).empty()) << "at the limit itself";
    scene.model.variant = Variant::Exact;
    EXPECT_TRUE(modelWarnings(scene, f, 0.35).empty()) << "the exact variant has no small-angle range";
    scene.solver.method = Method::Modal;
    ASSERT_EQ(modelWarnings(scene, f, 0.0).size(), 1u);
    EXPECT_NE(modelWarnings(scene, f, 0.0)[0].find("cannot integrate"), std::string::npos);
}

TEST(ModelChecks, PeakRotationReadsThePhiCoordinates) {
    auto s = std::make_shared<ViewSample>();
    s->q = {0.5, 0.0, 0.0, 0.01, -0.02, 0.0, /* RFE 2 */ 0.0, 0.0, 0.0, 0.0, 0.0, -0.25};
    EXPECT_DOUBLE_EQ(peakRotation({s}), 0.25) << "translations (0.5 m) are not rotations";
}

}  // namespace
}  // namespace rfem::view

namespace rfem::view {
namespace {

using test::pullUntil;

TEST(ViewerState, AnEditKeepsTheFormerRunForTheOverlay) {
    SolverHandoff handoff;
    SolverWorker worker(handoff);
    ViewerState state;
    state.handoff = &handoff;
    state.editedScene = loadScene(test::scenePath("spinup.toml"), {"time.end=0.5", "beam.n=3"});
    state.submitEditedScene();
    ASSERT_TRUE(pullUntil(state, [&] { return state.results.phase == RunPhase::Finished; }));
    EXPECT_EQ(state.traces.size(), 51u);
    EXPECT_TRUE(state.overlays.empty()) << "issue 19: no former run is offered with none";
    EXPECT_LE(state.magnify, 10.0);
    EXPECT_GE(state.magnify, 1.0);

    state.editedScene.model.base.joints.at(1).profile.rate = 3.0;  // an edit in the profile editor
    state.submitEditedScene();
    ASSERT_TRUE(pullUntil(state, [&] {
        return state.results.generation == 2 && state.results.phase == RunPhase::Finished;
    }));
    ASSERT_EQ(state.overlays.runs().size(), 1u);
    const KeptRun& former = state.overlays.runs()[0];
    EXPECT_EQ(former.results.generation, 1u);
    EXPECT_FALSE(former.pinned);
    EXPECT_EQ(former.traces.size(), 51u) << "the first run is there to compare";
    EXPECT_EQ(state.traces.size(), 51u);
    EXPECT_NE(state.traces.U2.back(), former.traces.U2.back()) << "a slower spin bends the link less";
}

TEST(ViewerState, AnInvalidProfileIsNotSubmitted) {
    SolverHandoff handoff;
    ViewerState state;
    state.handoff = &handoff;
    state.editedScene = loadScene(test::scenePath("spinup.toml"));
    JointProfile& p = state.editedScene.model.base.joints.at(1).profile;
    p.kind = JointProfile::Kind::Keyframes;
    p.times = {0.0};
    p.values = {0.0};
    state.submitEditedScene();
    EXPECT_NE(state.editError.find("joint 2"), std::string::npos) << state.editError;
    ResultsView view;
    handoff.copyNewResults(view);
    EXPECT_EQ(view.latestSubmitted, 0u) << "nothing reached the worker";
}

// The viewer shows the pre-flight estimate of each run, holds a run above the thresholds
// (1e8 rows here) until it is confirmed, and refuses one beyond the machine's memory.
TEST(ViewerState, ALargeRunWaitsForConfirmation) {
    SolverHandoff handoff;
    ViewerState state;
    state.handoff = &handoff;
    state.editedScene = loadScene(test::scenePath("spinup.toml"), {"time.end=1e5", "time.output_dt=1e-3", "beam.n=1"});
    state.submitEditedScene();
    EXPECT_NE(state.runEstimate.find("rows 100000001"), std::string::npos) << state.runEstimate;
    EXPECT_NE(state.largeRunWarning.find("time.output_dt"), std::string::npos) << state.largeRunWarning;
    ResultsView view;
    handoff.copyNewResults(view);
    EXPECT_EQ(view.latestSubmitted, 0u) << "held until confirmed";
    state.confirmLargeRun();
    handoff.copyNewResults(view);
    EXPECT_EQ(view.latestSubmitted, 1u);
    EXPECT_TRUE(state.largeRunWarning.empty());

    state.editedScene = loadScene(test::scenePath("spinup.toml"), {"beam.n=1000000", "time.end=1e4"});
    state.submitEditedScene();  // 1e6 samples of 6e6 coordinates: ~48 TB
    EXPECT_NE(state.editError.find("memory"), std::string::npos) << state.editError;
    handoff.copyNewResults(view);
    EXPECT_EQ(view.latestSubmitted, 1u) << "refused: not submitted";
}

}  // namespace
}  // namespace rfem::view
