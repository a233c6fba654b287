// Time integration of the paper's maneuvers and of conservative cases: the two methods agree,
// unstable models are reported (not hung on), energy is conserved where it should be.
#include <gtest/gtest.h>

#include "rfem/integrators.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

using test::Peaks, test::peaksOf;

class ManeuverTest : public ::testing::TestWithParam<const char*> {};

// RK4 at a small fixed step and CVODE BDF at rtol 1e-9 give the same tip traces over 30 s, to
// 1e-6 of each trace's peak: two unrelated methods agreeing checks both.
TEST_P(ManeuverTest, Rk4AndBdfAgree) {
    const Scene scene = loadScene(test::scenePath(GetParam()));
    const Model model(scene.model);
    SolverOptions rk4 = scene.solver, bdf = scene.solver;
    rk4.method = Method::Rk4;
    rk4.dt = 1e-4;
    bdf.method = Method::CvodeBdf;
    bdf.rtol = 1e-9;
    bdf.atol = 1e-12;
    const RunResult a = integrate(model, rk4, scene.time), b = integrate(model, bdf, scene.time);
    ASSERT_EQ(a.status, RunStatus::Ok) << a.message;
    ASSERT_EQ(b.status, RunStatus::Ok) << b.message;
    ASSERT_EQ(a.samples.size(), b.samples.size());
    ASSERT_EQ(a.samples.size(), 3001u);
    const Peaks p = peaksOf(b);
    Peaks d;
    for (size_t k = 0; k < a.samples.size(); ++k) {
        const TipDisplacement &x = a.samples[k].tip, &y = b.samples[k].tip;
        EXPECT_DOUBLE_EQ(a.samples[k].t, b.samples[k].t);
        d.U2 = std::max(d.U2, std::abs(x.U2 - y.U2));
        d.U3 = std::max(d.U3, std::abs(x.U3 - y.U3));
        d.theta = std::max(d.theta, std::abs(x.theta - y.theta));
        d.U = std::max(d.U, std::abs(x.U - y.U));
    }
    EXPECT_LT(d.U2, 1e-6 * p.U2);
    EXPECT_LT(d.U3, 1e-6 * p.U3);
    EXPECT_LT(d.theta, 1e-6 * p.theta);
    EXPECT_LT(d.U, 1e-6 * p.U);
    EXPECT_GT(p.U2, 1e-2);  // the maneuver does deflect the link
    std::printf("%s peaks: |U2| %.6e m, |U3| %.6e m, |θ| %.6e rad, |U| %.6e m\n", GetParam(), p.U2, p.U3, p.theta, p.U);
}

INSTANTIATE_TEST_SUITE_P(PaperManeuvers, ManeuverTest, ::testing::Values("deployment.toml", "spinup.toml"));

// WII with the linear variant diverges (it lacks centrifugal stiffening above the first
// in-plane frequency 4.7 rad/s): the run stops, says so and keeps the samples before it.
TEST(Dynamics, LinearSpinUpDivergesAndIsReported) {
    const Scene scene = loadScene(test::scenePath("spinup.toml"), {"model.variant=\"linear\""});
    const RunResult r = integrate(Model(scene.model), scene.solver, scene.time);
    EXPECT_EQ(r.status, RunStatus::Diverged);
    EXPECT_EQ(r.cause, FailureCause::PhysicalInstability) << r.message;
    EXPECT_NE(r.message.find("positive real eigenvalue"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("linear"), std::string::npos) << r.message;
    ASSERT_GT(r.samples.size(), 100u);
    EXPECT_LT(r.samples.back().t, scene.time.end);
    for (const Sample& s : r.samples) ASSERT_TRUE(std::isfinite(s.tip.U2));
}

// With the base at rest and no damping, a link released from a static deflection conserves
// T + V (static-linear variant: the equations are M q̈ + K q = 0).
TEST(Dynamics, StaticLinearConservesEnergy) {
    const test::ReleasedLink link = test::releasedFromStaticDeflection();
    const Model& model = link.model;
    RunControl control;
    control.initialState = link.y0;
    // RK4's energy error on an undamped oscillator falls like dt⁵ per period (it damps as
    // (ω dt)⁶): halving dt must shrink the drift by far more than 2, so it is numerical
    auto drift = [&](double dt, double* maxKinetic) {
        SolverOptions rk4;
        rk4.method = Method::Rk4;
        rk4.dt = dt;
        const RunResult r = integrate(model, rk4, {2.0, 0.01}, control);
        EXPECT_EQ(r.status, RunStatus::Ok) << r.message;
        const double E0 = r.samples.front().energy.kinetic + r.samples.front().energy.elastic;
        EXPECT_GT(E0, 0.0);
        EXPECT_EQ(r.samples.front().energy.kinetic, 0.0);
        double d = 0.0;
        *maxKinetic = 0.0;
        for (const Sample& s : r.samples) {
            d = std::max(d, std::abs(s.energy.kinetic + s.energy.elastic - E0) / E0);
            *maxKinetic = std::max(*maxKinetic, s.energy.kinetic / E0);
        }
        return d;
    };
    double maxKinetic = 0.0;
    const double coarse = drift(4e-5, &maxKinetic), fine = drift(2e-5, &maxKinetic);
    std::printf("relative energy drift over 2 s: %.3e at dt = 4e-5 s, %.3e at dt = 2e-5 s\n", coarse, fine);
    EXPECT_LT(fine, 1e-5);
    EXPECT_GT(coarse / fine, 16.0);
    EXPECT_GT(maxKinetic, 0.5);  // the energy really sloshes between T and V
}

// A rigid link (n = 0) spun at 6 rad/s on WII has the kinetic energy ½ Ω² I of a rigid body,
// with I = Σ m r_c² + h3 + h1 about the spin axis (axis 2 of {r}), hub radius L2 = 2 m.
TEST(Dynamics, RigidLinkKineticEnergyIsThatOfTheRigidBody) {
    const Scene scene = loadScene(test::scenePath("spinup.toml"), {"model.variant=\"rigid\"", "time.end=20.0"});
    const Model model(scene.model);
    ASSERT_EQ(model.rfeCount(), 0);
    const RunResult r = integrate(model, scene.solver, scene.time);
    ASSERT_EQ(r.status, RunStatus::Ok);
    const RigidElement& el = model.division().elements[0];
    const double hub = 2.0, omega = 6.0;
    const double inertia = el.m * (hub + el.x3c) * (hub + el.x3c) + el.h3 + el.h1;
    EXPECT_NEAR(r.samples.back().energy.kinetic, 0.5 * omega * omega * inertia, 1e-9 * 0.5 * omega * omega * inertia);
    EXPECT_EQ(r.samples.back().tip.U2, 0.0);
}

// A cancelled run stops at once and keeps what it computed.
TEST(Dynamics, CancelKeepsComputedSamples) {
    const Scene scene = loadScene(test::scenePath("spinup.toml"));
    std::atomic<bool> cancel{false};
    RunControl control;
    control.cancel = &cancel;
    size_t seen = 0;
    control.onSample = [&](const Sample&) {
        if (++seen == 50) cancel = true;
    };
    const RunResult r = integrate(Model(scene.model), scene.solver, scene.time, control);
    EXPECT_EQ(r.status, RunStatus::Cancelled);
    EXPECT_EQ(r.samples.size(), 50u);
}

}  // namespace
}  // namespace rfem
