// gauss6 and radau5 (integrator_collocation.cpp): orders of convergence at the nodes and between
// them, energy on an undamped link at steps far beyond the stiff modes, the spin-up against an
// independent reference over the whole maneuver, restarts, and Newton failures reported.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "rfem/integrators.hpp"
#include "stepper.hpp"
#include "free_link_modes.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

using test::freeLink;
using test::Mode;
using test::modalError;
using test::modeOf;

SolverOptions collocation(const char* method, double dt) {
    SolverOptions o;
    o.method = test::methodNamed(method);
    o.dt = dt;
    o.rtol = 1e-13;  // Newton converged far below the truncation error
    o.atol = 1e-16;
    return o;
}

struct CollocationOrderCase {
    const char* method;
    double nodeOrder;  // at the step ends: 2s = 6 (Gauss), 2s − 1 = 5 (Radau IIA)
};

class CollocationOrder : public ::testing::TestWithParam<CollocationOrderCase> {};

// The lowest mode of the free link, ω h from 0.8 to 0.2: at the nodes the error falls as h^p;
// between them (the quintic Hermite outputs) at least as h^4.5 and stays within a small factor
// of the nodes' error.
TEST_P(CollocationOrder, ObservedOrdersMatchTheory) {
    const CollocationOrderCase c = GetParam();
    const Model model = freeLink(4);
    const Mode mode = modeOf(model, 0);
    const double period = 2.0 * M_PI / mode.omega;
    std::vector<double> atNodes, between;
    for (double wh : {0.8, 0.4, 0.2}) {
        const double h = wh / mode.omega;
        atNodes.push_back(modalError(model, mode, collocation(c.method, h), 10.0 * period, h));
        // outputs off the nodes: an interval that is not a fraction of the step
        between.push_back(modalError(model, mode, collocation(c.method, h), 10.0 * period, h / 3.7));
    }
    const double nodeOrder = std::log2(atNodes[1] / atNodes[2]);
    const double outputOrder = std::log2(between[1] / between[2]);
    std::printf("%s: node errors %.3e %.3e %.3e (order %.2f); output errors %.3e %.3e %.3e (order %.2f)\n", c.method,
                atNodes[0], atNodes[1], atNodes[2], nodeOrder, between[0], between[1], between[2], outputOrder);
    EXPECT_NEAR(nodeOrder, c.nodeOrder, 0.35);
    EXPECT_GT(outputOrder, 4.5);
    EXPECT_LT(between[1], 10.0 * atNodes[1]);
}

INSTANTIATE_TEST_SUITE_P(Methods, CollocationOrder,
                         ::testing::Values(CollocationOrderCase{"gauss6", 6.0}, CollocationOrderCase{"radau5", 5.0}),
                         [](const auto& p) { return std::string(p.param.method); });

// A link released from a static deflection (every mode excited, ω_max h ≈ 150): Gauss–Legendre
// conserves the energy of the linear undamped link (a quadratic invariant) to the Newton
// tolerance; Radau IIA damps the modes it cannot resolve, so the energy falls.
TEST(CollocationEnergy, GaussConservesRadauDissipates) {
    const test::ReleasedLink link = test::releasedFromStaticDeflection();
    RunControl control;
    control.initialState = link.y0;
    auto drift = [&](const char* method) {
        SolverOptions o = collocation(method, 0.02);
        o.rtol = 1e-12, o.atol = 1e-15;
        const RunResult r = integrate(link.model, o, {2.0, 0.02}, control);
        EXPECT_EQ(r.status, RunStatus::Ok) << r.message;
        const double E0 = r.samples.front().energy.kinetic + r.samples.front().energy.elastic;
        double worst = 0.0, last = 0.0;
        for (const Sample& s : r.samples) {
            last = (s.energy.kinetic + s.energy.elastic - E0) / E0;
            worst = std::max(worst, std::abs(last));
        }
        std::printf("%s: largest relative energy change %.3e, at the end %.3e\n", method, worst, last);
        return std::make_pair(worst, last);
    };
    EXPECT_LT(drift("gauss6").first, 1e-9);
    EXPECT_LT(drift("radau5").second, -1e-4);
}

// The whole WII spin-up (30 s) against RK4 at 0.1 ms (which agrees with DOPRI5 at rtol 1e-11
// to 1e-13 m): the scene's own setting, that of the speed target (dt 50 ms), reaches 1e-6 m on
// U2, U3, U (the target is 1e-5 m) and 2e-5 rad on θ; dt = 40 ms 1e-5 rad; dt = 25 ms with tighter
// Newton tolerances is ten times better than that.
TEST(CollocationSpinUp, ReachesTheTargetAccuracyOverTheWholeManeuver) {
    const Scene refScene = loadScene(test::scenePath("spinup.toml"), {"solver.method=rk4", "solver.dt=1e-4"});
    const Model model(refScene.model);
    const RunResult ref = integrate(model, refScene.solver, refScene.time);
    ASSERT_EQ(ref.status, RunStatus::Ok) << ref.message;
    struct Case {
        std::vector<std::string> overrides;
        double displacement, twist;  // [m], [rad]
    };
    for (const Case& c : {Case{{}, 1e-6, 2e-5},
                          Case{{"solver.method=gauss6", "solver.dt=0.04", "solver.rtol=1e-5", "solver.atol=1e-7"}, 1e-6, 1e-5},
                          Case{{"solver.method=gauss6", "solver.dt=0.025", "solver.rtol=1e-7", "solver.atol=1e-9"}, 1e-6, 1e-6},
                          Case{{"solver.method=radau5", "solver.dt=0.04", "solver.rtol=1e-5", "solver.atol=1e-7"}, 1e-5, 2e-5}}) {
        const Scene scene = loadScene(test::scenePath("spinup.toml"), c.overrides);
        const RunResult r = integrate(model, scene.solver, scene.time);
        ASSERT_EQ(r.status, RunStatus::Ok) << r.message;
        ASSERT_EQ(r.samples.size(), ref.samples.size());
        double displacement = 0.0, twist = 0.0;
        for (size_t k = 0; k < r.samples.size(); ++k) {
            const TipDisplacement &a = r.samples[k].tip, &b = ref.samples[k].tip;
            displacement = std::max({displacement, std::abs(a.U2 - b.U2), std::abs(a.U3 - b.U3), std::abs(a.U - b.U)});
            twist = std::max(twist, std::abs(a.theta - b.theta));
        }
        std::printf("%s dt = %g: max tip error %.3e m, twist %.3e rad, %ld steps, %ld RHS\n", methodName(scene.solver.method).c_str(),
                    scene.solver.dt, displacement, twist, r.stats.steps, r.stats.rhsEvaluations);
        EXPECT_LT(displacement, c.displacement) << scene.solver.method;
        EXPECT_LT(twist, c.twist) << scene.solver.method;
    }
}

// A restart (Model::reparametrize) from the state the stepper itself reached continues the
// same solution: the step grid starts again there, the rest is within the truncation error.
TEST(CollocationRestart, ContinuesTheSameSolution) {
    const Scene scene = loadScene(test::scenePath("spinup.toml"),
                                  {"time.end=4", "solver.method=gauss6", "solver.dt=0.04", "solver.rtol=1e-9", "solver.atol=1e-11"});
    const Model model(scene.model);
    std::vector<double> y0(static_cast<size_t>(model.stateSize()), 0.0), a(y0), b(y0);
    auto straight = makeCollocationStepper(model, scene.solver, 0.01, y0.data());
    straight->advanceTo(4.0, a.data());
    auto restarted = makeCollocationStepper(model, scene.solver, 0.01, y0.data());
    restarted->advanceTo(2.01, b.data());  // mid-step: the grid restarts off the old one
    restarted->restartFrom(2.01, b.data());
    restarted->advanceTo(4.0, b.data());
    double difference = 0.0, size = 0.0;
    for (size_t k = 0; k < a.size(); ++k) difference = std::max(difference, std::abs(a[k] - b[k])), size = std::max(size, std::abs(a[k]));
    EXPECT_GT(size, 1e-3);
    EXPECT_LT(difference, 1e-5 * size);
}

// Newton tolerances below rounding (1e-16) cannot be met at any step: after the fresh Jacobian
// and the shorter steps the run fails, and the message names the method, the step, its time and
// its size.
TEST(CollocationFailure, NewtonFailureIsReportedWithMethodTimeAndStep) {
    for (const char* method : {"gauss6", "radau5"}) {
        const Scene scene = loadScene(test::scenePath("spinup.toml"), {std::string("solver.method=") + method, "solver.dt=0.04",
                                                                        "solver.rtol=1e-16", "solver.atol=1e-30"});
        const Model model(scene.model);
        const RunResult r = integrate(model, scene.solver, scene.time);
        ASSERT_EQ(r.status, RunStatus::Failed) << method;
        EXPECT_EQ(r.cause, FailureCause::SolverFailure);
        for (const std::string& part : {std::string(method) + ": the Newton iteration did not converge", std::string("in step "),
                                        std::string("from t = "), std::string("dt = 0.04 s"), std::string("steps down to 3.90625e-05 s"),
                                        std::string("smaller solver.dt")})
            EXPECT_NE(r.message.find(part), std::string::npos) << r.message;
    }
}

// The WI deployment under gravity on the exact variant (the tip turns by 3 rad at 8 s; the
// scene's dt is 20 ms), run by both collocation methods.
RunResult violentDeployment(const char* method, const char* dt) {
    const Scene scene = loadScene(test::scenePath("deployment.toml"), {"model.gravity=[0,0,-9.81]", "model.variant=exact",
                                                                       std::string("solver.method=") + method,
                                                                       std::string("solver.dt=") + dt});
    const Model model(scene.model);
    return integrate(model, scene.solver, scene.time);
}

// Steps halve down to dt/1024 where Newton fails, each shorter step of the exact variant with a
// Jacobian at its own predicted middle stage: the roll-up's tip moment, applied at once, turns the
// tip element by half a radian within a fraction of a millisecond (its bending mode, overdamped
// by the scene's βK, at ~2e5 rad/s). At dt 20 ms both methods failed at t = 0 with steps down to
// dt/32 (radau5, with the longer step's Jacobian kept, still at t = 0.02 s with dt/1024); they now
// run through and agree with the scene's cvode-bdf to 5e-5 of the peaks (measured 4.3e-5 and
// 4.5e-5 in U3), in 0.11 and 0.07 s of CPU against 1.4 s.
TEST(CollocationFailureLong, StepsHalveDeepEnoughForTheRollUp) {
    const Scene scene = loadScene(test::scenePath("roll_up.toml"));
    const Model model(scene.model);
    const RunResult bdf = integrate(model, scene.solver, scene.time);
    ASSERT_EQ(bdf.status, RunStatus::Ok) << bdf.message;
    for (Method method : {Method::Gauss6, Method::Radau5}) {
        SolverOptions collocation = scene.solver;
        collocation.method = method, collocation.dt = 0.02;
        const RunResult r = integrate(model, collocation, scene.time);
        ASSERT_EQ(r.status, RunStatus::Ok) << r.message;
        ASSERT_EQ(r.samples.size(), bdf.samples.size());
        double u3 = 0.0, u = 0.0, peakU3 = 0.0, peakU = 0.0;
        for (size_t k = 0; k < bdf.samples.size(); ++k) {
            u3 = std::max(u3, std::abs(r.samples[k].tip.U3 - bdf.samples[k].tip.U3));
            u = std::max(u, std::abs(r.samples[k].tip.U - bdf.samples[k].tip.U));
            peakU3 = std::max(peakU3, std::abs(bdf.samples[k].tip.U3)), peakU = std::max(peakU, std::abs(bdf.samples[k].tip.U));
        }
        EXPECT_GT(peakU, 1.0);  // it curls up
        EXPECT_LT(u3, 1e-4 * peakU3) << methodName(method);
        EXPECT_LT(u, 1e-4 * peakU) << methodName(method);
    }
}

// A shortened step is held before it grows back (CollocationStepper::step). Growing back as soon
// as it was on the longer step's grid, this run failed again at every other step: radau5 took
// 10504 steps with 11150 rejected, and gauss6 failed at t = 27.1 s. Held: 13880 steps, 966
// rejected (radau5) and 19797, 892 (gauss6), both through the 30 s; with a new Jacobian at each
// shorter step's stage (StepsHalveDeepEnoughForTheRollUp) 13623, 978 and 17726, 868.
TEST(CollocationFailureLong, ShortenedStepsAreHeldThroughTheViolentDeployment) {
    for (const char* method : {"gauss6", "radau5"}) {
        const RunResult r = violentDeployment(method, "0.02");
        ASSERT_EQ(r.status, RunStatus::Ok) << method << ": " << r.message;
        EXPECT_EQ(r.samples.back().t, 30.0) << method;
        EXPECT_LT(r.stats.rejectedSteps, 0.1 * r.stats.steps) << method;
    }
}

// The step of gauss6 and radau5 may span output intervals (they interpolate); the other
// fixed-step methods keep dt ≤ time.output_dt.
TEST(CollocationScene, StepMaySpanOutputIntervals) {
    const Scene s = loadScene(test::scenePath("spinup.toml"), {"solver.method=gauss6", "solver.dt=0.5"});
    EXPECT_DOUBLE_EQ(s.solver.dt, 0.5);
    EXPECT_THROW(loadScene(test::scenePath("spinup.toml"), {"solver.method=newmark", "solver.dt=0.5"}), SceneError);
}

}  // namespace
}  // namespace rfem
