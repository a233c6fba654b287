// The error budget (error_budget.hpp), the scene edits of --write (scene_edit.hpp) and the
// advisor (advisor.hpp): its predictions against errors measured independently (the exact
// variant at large n, tight tolerances), and its choices on the paper's maneuvers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "rfem/scene.hpp"
#include "rfem/studies/advisor.hpp"
#include "rfem/studies/error_budget.hpp"
#include "rfem/studies/scene_edit.hpp"
#include "rfem/studies/thread_executor.hpp"
#include "test_support.hpp"

namespace rfem::studies {
namespace {

// X_n(t) = L(t) + c(t) / n^p per trace, p = 2, 1, 3, 2
TipSeries synthetic(double n) {
    TipSeries s;
    const std::array<double, 4> p{2, 1, 3, 2};
    for (int i = 0; i <= 100; ++i) {
        const double t = 0.01 * i;
        const std::array<double, 4> limit{std::sin(3 * t), 0.1 * t, std::cos(t), t * t};
        std::array<double, 4> v{};
        for (int k = 0; k < 4; ++k) v[k] = limit[k] + (1 + t) * std::pow(n, -p[k]);
        s.t.push_back(t);
        s.tip.push_back({v[0], v[1], v[2], v[3]});
    }
    return s;
}

TEST(ErrorBudget, ExtrapolationFindsTheLimitAndTheOrderOfEachTrace) {
    const Extrapolation x = extrapolateInN(synthetic(6), synthetic(12), synthetic(24));
    const std::array<double, 4> p{2, 1, 3, 2};
    for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(x.order[k], p[k], 1e-9) << kTraceNames[k];
        EXPECT_EQ(x.asymptotic[k], true) << kTraceNames[k];
    }
    // the Richardson limit removes the leading term exactly
    const TraceErrors e = errorsOf(seriesDifference(x.limit, synthetic(INFINITY)), tracePeaks(synthetic(INFINITY)));
    for (int k = 0; k < 4; ++k) EXPECT_LT(e.abs[k], 1e-9) << kTraceNames[k];
    EXPECT_TRUE(x.note.empty());
}

TEST(ErrorBudget, ATraceThatDoesNotConvergeIsSaidSo) {
    TipSeries a = synthetic(6), b = synthetic(12), c = synthetic(24);
    for (size_t i = 0; i < c.tip.size(); ++i) {  // U2 changes by the same amount at each doubling
        a.tip[i].U2 = 0.0, b.tip[i].U2 = 1.0, c.tip[i].U2 = 2.0;
    }
    const Extrapolation x = extrapolateInN(a, b, c);
    EXPECT_FALSE(x.asymptotic[0]);
    EXPECT_NE(x.note.find("U2: not converging"), std::string::npos) << x.note;
    // the finest run's error is taken as the last change, not extrapolated away
    EXPECT_DOUBLE_EQ(x.limit.tip[5].U2, 3.0);
}

TEST(ErrorBudget, IntegrationErrorIsOrderAware) {
    // y_h = y + c h^p: from h and h/2 the estimate is the error of y_h itself
    for (int p : {2, 4, 6}) {
        TipSeries exact, coarse, fine;
        const double h = 0.1, c = 3.0;
        for (int i = 0; i < 10; ++i) {
            const double t = 0.1 * i, y = std::sin(t);
            exact.t.push_back(t), coarse.t.push_back(t), fine.t.push_back(t);
            exact.tip.push_back({y, y, y, y});
            const double ec = c * std::pow(h, p) * (1 + t), ef = c * std::pow(h / 2, p) * (1 + t);
            coarse.tip.push_back({y + ec, y + ec, y + ec, y + ec});
            fine.tip.push_back({y + ef, y + ef, y + ef, y + ef});
        }
        const TipSeries estimate = integrationErrorSeries(coarse, fine, p);
        const TipSeries actual = seriesDifference(coarse, exact);
        for (size_t i = 0; i < actual.tip.size(); ++i) EXPECT_NEAR(estimate.tip[i].U2, actual.tip[i].U2, 1e-13) << p;
    }
}

TEST(ErrorBudget, ATraceThatStaysZeroHasNoRelativeError) {
    TipSeries s = synthetic(6);
    for (TipDisplacement& d : s.tip) d.U3 = 0.0;
    const TraceErrors e = errorsOf(s, tracePeaks(s));
    EXPECT_TRUE(std::isnan(e.rel[1]));
    EXPECT_FALSE(std::isnan(e.rel[0]));
    EXPECT_DOUBLE_EQ(e.worst({false, true, false, false}), 0.0) << "a zero trace is met by any model";
}

TEST(SceneEdit, ChangesKeysInPlaceKeepingCommentsAndAddsMissingOnes) {
    const std::string text =
        "# my scene\n[time]\nend = 2.0\noutput_dt = 0.01\n\n[beam]\nn = 6   # my division\n\n[[beam.segments]]\n"
        "length = 8.0\nE = 6.895e10\nG = 2.6519e10\nrho = 2766.67\nF = 7.3e-5\nJ1 = 8.2e-9\nJ2 = 8.2e-9\n"
        "kappa = 2.4e-11\n\n[model]\nvariant = \"nonlinear\"  # paper\n";
    const std::string edited = applyKeyEdits(text, {{"beam.n", "24", "finer"},
                                                    {"model.variant", "\"exact\"", "finite rotations"},
                                                    {"solver.dt", "0.04", "new table"}});
    EXPECT_NE(edited.find("# my scene\n"), std::string::npos);
    EXPECT_NE(edited.find("# rfem advise: finer (was 6)\nn = 24   # my division\n"), std::string::npos) << edited;
    EXPECT_NE(edited.find("variant = \"exact\"  # paper"), std::string::npos) << edited;
    EXPECT_NE(edited.find("[solver]\ndt = 0.04   # rfem advise: new table"), std::string::npos) << edited;
    EXPECT_NE(edited.find("length = 8.0\n"), std::string::npos) << "a key of [[beam.segments]] is not [beam]'s";
    const Scene s = parseScene(edited, "edited");
    EXPECT_EQ(s.model.n, 24);
    EXPECT_EQ(s.model.variant, Variant::Exact);
    EXPECT_DOUBLE_EQ(s.solver.dt, 0.04);
    EXPECT_THROW(applyKeyEdits(text, {{"nodot", "1", ""}}), std::invalid_argument);
}

TEST(Advisor, RefusesOptionsOutOfRangeBeforeAnyRun) {
    const Scene scene = loadScene(test::scenePath("spinup.toml"));
    ThreadExecutor executor(1);
    AdviseOptions o;
    o.tolerance = 0.0;
    EXPECT_THROW(advise(scene, o, executor), std::invalid_argument);
    o.tolerance = 0.01, o.budgetSeconds = -1;
    EXPECT_THROW(advise(scene, o, executor), std::invalid_argument);
    o.budgetSeconds = 10, o.traces = {false, false, false, false};
    EXPECT_THROW(advise(scene, o, executor), std::invalid_argument);
}

// A run of `scene` with overrides, never cancelled.
TipSeries traces(const Scene& scene, const std::vector<std::string>& overrides) {
    ThreadExecutor executor(1);
    const auto shared = std::make_shared<const Scene>(scene);
    const Scene probe = parseScene(sceneToToml(scene), "test", overrides);
    RunSpec spec{shared, "test", overrides, 0, methodName(probe.solver.method), "", "", false};
    std::vector<RunOutcome> out =
        executor.run({{1e9, [&](RunBudget& b) { return std::vector<RunOutcome>{runSpec(spec, b)}; }}}).at(0);
    EXPECT_EQ(out.at(0).record.status, BenchStatus::Ok) << out[0].record.message;
    return out[0].traces;
}

// Each predicted error within a factor 3 of the measured one, on the traces where the measured
// error is resolved (above 1e-7 of the peak) and the trace does not stay zero.
void expectWithinFactorThree(const TraceErrors& predicted, const TraceErrors& measured, const std::string& what) {
    for (int k = 0; k < 4; ++k) {
        if (std::isnan(measured.rel[k]) || measured.rel[k] < 1e-7) continue;
        const double ratio = predicted.abs[k] / measured.abs[k];
        std::cout << "[ ratio    ] " << what << " " << kTraceNames[k] << ": predicted / measured = " << ratio << "\n";
        EXPECT_TRUE(ratio > 1.0 / 3.0 && ratio < 3.0)
            << what << " " << kTraceNames[k] << ": predicted " << predicted.abs[k] << ", measured " << measured.abs[k];
    }
}

// The budget's causes against errors measured independently of the advisor's probes: the truth
// is the exact variant at n = 96 (gauss6 dt 0.02 s, Newton rtol 1e-10), the integration measured
// against gauss6 at dt 0.01 s. The scene as given integrates with Newmark at 2 ms (an
// integration error well resolved) so that every cause shows.
void checkPredictions(const Scene& scene, double endTime) {
    const std::vector<std::string> shorter{"time.end=" + std::to_string(endTime)};
    const Scene s = parseScene(sceneToToml(scene), "test", {shorter[0], "solver.method=newmark", "solver.dt=0.002"});
    ThreadExecutor executor(2);
    AdviseOptions o;
    o.sceneName = "test";
    const Advice a = advise(s, o, executor);
    const std::vector<std::string> tight{"solver.method=gauss6", "solver.dt=0.01", "solver.rtol=1e-10", "solver.atol=1e-12"};
    auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> all = tight;
        all.insert(all.end(), extra.begin(), extra.end());
        return traces(s, all);
    };
    const TipSeries truth = traces(s, {"model.variant=exact", "beam.n=96", "solver.method=gauss6", "solver.dt=0.02",
                                       "solver.rtol=1e-10", "solver.atol=1e-12"});
    const auto peaks = tracePeaks(truth);
    const TipSeries given = traces(s, {}), nonlinear = with({}), exact = with({"model.variant=exact"});
    expectWithinFactorThree(a.given.integration, errorsOf(seriesDifference(given, nonlinear), peaks), "integration");
    expectWithinFactorThree(a.given.discretisation, errorsOf(seriesDifference(exact, truth), peaks), "discretisation");
    expectWithinFactorThree(a.given.variant, errorsOf(seriesDifference(nonlinear, exact), peaks), "variant");
    expectWithinFactorThree(a.given.total, errorsOf(seriesDifference(given, truth), peaks), "total as given");
    ASSERT_TRUE(a.meetsTolerance);
    std::cout << "[ advice   ]";
    for (const std::string& change : a.overrides) std::cout << " " << change;
    std::cout << "\n";
    const TipSeries run = traces(s, a.overrides);
    const TraceErrors recommended = errorsOf(seriesDifference(run, truth), peaks);
    expectWithinFactorThree(a.recommended.total, recommended, "total recommended");
    // the recommendation's integration (gauss6 or radau5, from its run at dt/2 or the probe's)
    // against the same model integrated tightly
    std::vector<std::string> tightly = a.overrides;
    tightly.insert(tightly.end(), tight.begin(), tight.end());
    expectWithinFactorThree(a.recommended.integration, errorsOf(seriesDifference(run, traces(s, tightly)), peaks),
                            "integration recommended");
    for (int k = 0; k < 4; ++k)
        if (!std::isnan(recommended.rel[k])) {
            EXPECT_LT(recommended.rel[k], o.tolerance) << kTraceNames[k];
        }
}

TEST(Advisor, PredictionsWithinAFactorThreeOfMeasuredErrorsOnAShortSpinUp) {
    checkPredictions(loadScene(test::scenePath("spinup.toml")), 4.0);
}

TEST(AdvisorLong, PredictionsWithinAFactorThreeOfMeasuredErrorsOnTheSpinUp) {
    checkPredictions(loadScene(test::scenePath("spinup.toml")), 30.0);
}

Advice adviseOn(const std::string& file, const std::vector<std::string>& overrides, double tol, std::array<bool, 4> traces,
                Executor* executor = nullptr) {
    const Scene s = loadScene(test::scenePath(file), overrides);
    ThreadExecutor threads(2);
    AdviseOptions o;
    o.tolerance = tol, o.traces = traces, o.sceneName = file;
    return advise(s, o, executor ? *executor : threads);
}

// A shared machine's noise, made to order: the CPU of every run of one variant's probes is
// reported `factor` times what it was (their results untouched).
class SlowedVariantExecutor final : public Executor {
public:
    SlowedVariantExecutor(const std::string& variant, double factor) : prefix_(variant + ", n = "), factor_(factor) {}
    std::vector<std::vector<RunOutcome>> run(const std::vector<BudgetedTask>& tasks) override {
        std::vector<std::vector<RunOutcome>> done = threads_.run(tasks);
        for (std::vector<RunOutcome>& runs : done)
            for (RunOutcome& r : runs)
                if (r.record.family.rfind(prefix_, 0) == 0) r.record.cpuSeconds *= factor_, ++slowed;
        return done;
    }
    int slowed = 0;

private:
    ThreadExecutor threads_{2};
    std::string prefix_;
    double factor_;
};

// Every exact run failing (its outcome made so, its message the executor's): the advice has no
// truth and says why in the first failed run's words, without asking for a larger budget, which
// only helps runs the budget cut short (AdviseCli.NoTruthExitsThreeAskingForABudgetWhereItCutRunsShort).
class FailingVariantExecutor final : public Executor {
public:
    explicit FailingVariantExecutor(const std::string& variant) : prefix_(variant + ", n = ") {}
    std::vector<std::vector<RunOutcome>> run(const std::vector<BudgetedTask>& tasks) override {
        std::vector<std::vector<RunOutcome>> done = threads_.run(tasks);
        for (std::vector<RunOutcome>& runs : done)
            for (RunOutcome& r : runs)
                if (r.record.family.rfind(prefix_, 0) == 0)
                    r.record.status = BenchStatus::Failed, r.record.message = "gauss6: the Newton iteration did not converge (test)";
        return done;
    }

private:
    ThreadExecutor threads_{2};
    std::string prefix_;
};

TEST(AdvisorNoTruth, QuotesTheFailedExactRunAndAsksForNoBudget) {
    FailingVariantExecutor failing("exact");
    try {
        adviseOn("spinup.toml", {"time.end=2"}, 0.01, {true, true, true, true}, &failing);
        FAIL() << "advice without a truth";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("no truth to measure against; exact, n = 3"), std::string::npos) << what;
        EXPECT_NE(what.find("the Newton iteration did not converge (test)"), std::string::npos) << what;
        EXPECT_EQ(what.find("--budget"), std::string::npos) << what;
    }
}

// An exact scene keeps exact: the reasoning gives the element rotations of the nonlinear run at
// the scene's n (exact runs do not measure them; it printed 0.00 rad) and how far that run is.
TEST(AdvisorExactScene, KeepsExactWithTheNonlinearRunsRotationsAndError) {
    const Advice a = adviseOn("spinup.toml", {"time.end=4", "model.variant=exact"}, 0.01, {true, true, true, true});
    ASSERT_FALSE(a.reasoning.empty());
    const std::string& line = a.reasoning.front();
    EXPECT_EQ(line.rfind("exact kept: peak element rotation ", 0), 0u) << line;
    EXPECT_EQ(line.find("peak element rotation 0.00 rad"), std::string::npos) << line;
    EXPECT_NE(line.find("(nonlinear, n = 6); the nonlinear model is off by "), std::string::npos) << line;
}

TEST(AdvisorLong, SpinUpAtOnePercentNeedsTheExactVariant) {
    const Advice a = adviseOn("spinup.toml", {}, 0.01, {true, true, true, true});
    EXPECT_TRUE(a.meetsTolerance);
    EXPECT_EQ(a.variant, Variant::Exact);
    EXPECT_GT(a.given.variant.rel[2], 0.1) << "the small-angle model twists ~18 % too far";
    EXPECT_GT(a.given.variant.rel[3], 0.5) << "and cannot shorten";
}

// The in-plane deflection alone at 2 %: the paper's small-angle model suffices. (With U3 too it
// does not: on WII it is 39 % off in U3 at every n, the twist coupling through the offset e.)
TEST(AdvisorLong, SpinUpInPlaneAtTwoPercentAcceptsNonlinear) {
    const Advice a = adviseOn("spinup.toml", {}, 0.02, {true, false, false, false});
    EXPECT_TRUE(a.meetsTolerance);
    EXPECT_EQ(a.variant, Variant::Nonlinear);
}

// Kane's uniform beam stays in its plane: the recommendation takes planar coordinates, and their
// reduction error, against the full run of the same setting, is round-off (the planar equations
// are the full ones' in-plane rows), not that setting's integration error against a finer step.
TEST(AdvisorLong, UniformSpinUpTakesPlanarCoordinatesAtRoundOff) {
    const Advice a = adviseOn("uniform_spinup.toml", {}, 0.01, {true, true, true, true});
    EXPECT_TRUE(a.meetsTolerance);
    EXPECT_EQ(a.variant, Variant::Exact) << "the small-angle model cannot shorten (U)";
    EXPECT_NE(std::find(a.overrides.begin(), a.overrides.end(), "model.coordinates=planar"), a.overrides.end());
    ASSERT_TRUE(a.recommended.hasReduction);
    for (int k : {0, 3}) EXPECT_LT(a.recommended.reduction.rel[k], 1e-9) << "trace " << k;  // U2, U (U3, θ stay 0)
}

// Linear is nonlinear without Ω, so at the same n and step it costs no more, however the clock
// reads: with every linear run timed 1.5x over (past the 25 % taken as noise; CI's 2-core
// machine under ctest -j2 once timed it 30 % over and the advisor took nonlinear) it still wins.
TEST(AdvisorLong, SlowDeploymentAcceptsLinear) {
    SlowedVariantExecutor noisy("linear", 1.5);
    const Advice a = adviseOn("deployment.toml",
                              {"time.end=60", "base.joints[0].profile.duration=60", "base.joints[1].profile.duration=60",
                               "base.joints[2].profile.duration=60"},
                              0.01, {true, true, true, false}, &noisy);
    EXPECT_GT(noisy.slowed, 0);
    EXPECT_TRUE(a.meetsTolerance);
    EXPECT_EQ(a.variant, Variant::Linear);
}

}  // namespace
}  // namespace rfem::studies
