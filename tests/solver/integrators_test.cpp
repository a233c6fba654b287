// The integration methods: order of convergence against an exact solution, energy behaviour
// on a conservative system, stability limits (numerical) told apart from physical
// instability, and agreement with each other on the paper's spin-up.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "rfem/integrators.hpp"
#include "free_link_modes.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

using test::freeLink;
using test::Mode;
using test::modeOf;

// Max error of q against the exact solution, sampled off the extremes of cos (a phase error
// there shows only squared).
double modalError(const Model& model, const Mode& mode, const SolverOptions& options, double end) {
    return test::modalError(model, mode, options, end, end / 27.3);
}

struct OrderCase {
    const char* method;
    double expectedOrder;
    double hhtAlpha;
};

class OrderTest : public ::testing::TestWithParam<OrderCase> {};

// On the highest mode (ω_max, steps with ω h from 0.4 to 0.1) the error falls as h^p with the
// method's order p: RK4 4, DOPRI5 (fixed steps) 5, Newmark and HHT-α 2.
TEST_P(OrderTest, ObservedOrderMatchesTheory) {
    const OrderCase c = GetParam();
    const Model model = freeLink(4);
    const Mode mode = modeOf(model, -1);
    const double period = 2.0 * M_PI / mode.omega;
    std::vector<double> errors;
    for (double wh : {0.4, 0.2, 0.1}) {
        SolverOptions o;
        o.method = test::methodNamed(c.method);
        o.fixedStep = true;
        o.hhtAlpha = c.hhtAlpha;
        o.rtol = 1e-13;  // Newton converged far below the truncation error
        o.atol = 1e-16;
        o.dt = wh / mode.omega;
        errors.push_back(modalError(model, mode, o, 10.0 * period));
    }
    const double order = std::log2(errors[1] / errors[2]);
    std::printf("%s%s: errors %.3e %.3e %.3e, observed order %.2f\n", c.method, c.hhtAlpha ? " (HHT)" : "", errors[0],
                errors[1], errors[2], order);
    EXPECT_NEAR(order, c.expectedOrder, 0.35);
    EXPECT_LT(errors[2], errors[0]);
}

INSTANTIATE_TEST_SUITE_P(Methods, OrderTest,
                         ::testing::Values(OrderCase{"rk4", 4.0, 0.0}, OrderCase{"dopri5", 5.0, 0.0},
                                           OrderCase{"newmark", 2.0, 0.0}, OrderCase{"newmark", 2.0, -0.1}),
                         [](const auto& p) { return std::string(p.param.method) + (p.param.hhtAlpha ? "_hht" : ""); });

// BDF at tight tolerances: the error follows the tolerance (100× tighter: 10× to 10⁴× smaller).
TEST(OrderTest, BdfErrorFollowsTolerance) {
    const Model model = freeLink(4);
    const Mode mode = modeOf(model, 0);
    SolverOptions o;
    o.method = Method::CvodeBdf;
    o.rtol = 1e-7, o.atol = 1e-12;
    const double loose = modalError(model, mode, o, 3.0);
    o.rtol = 1e-9, o.atol = 1e-14;
    const double tight = modalError(model, mode, o, 3.0);
    std::printf("cvode-bdf: error %.3e at rtol 1e-7, %.3e at rtol 1e-9\n", loose, tight);
    EXPECT_GT(loose / tight, 10.0);
    EXPECT_LT(loose / tight, 1e4);
}

double energyDrift(const Model& model, const std::vector<double>& y0, SolverOptions o, double end) {
    RunControl control;
    control.initialState = y0;
    const RunResult r = integrate(model, o, {end, 0.01}, control);
    EXPECT_EQ(r.status, RunStatus::Ok) << r.message;
    const double E0 = r.samples.front().energy.kinetic + r.samples.front().energy.elastic;
    double drift = 0.0;
    for (const Sample& s : r.samples) drift = std::max(drift, std::abs(s.energy.kinetic + s.energy.elastic - E0) / E0);
    return drift;
}

// A link released from a static deflection (all modes excited): average-acceleration
// Newmark conserves the energy at any step, even ω_max dt ≈ 70; HHT-α dissipates; the drift
// of each method is reported.
TEST(Energy, NewmarkConservesAtAnyStepAndHhtDissipates) {
    const test::ReleasedLink link = test::releasedFromStaticDeflection();
    const Model& model = link.model;
    const std::vector<double>& y0 = link.y0;
    SolverOptions o;
    o.method = Method::Newmark;
    o.rtol = 1e-12, o.atol = 1e-15;
    for (double dt : {1e-2, 1e-3, 1e-4}) {
        o.dt = dt;
        const double drift = energyDrift(model, y0, o, 2.0);
        std::printf("newmark dt = %g s (ω_max dt = %.3g): energy drift %.2e\n", dt, highestFrequency(model) * dt, drift);
        EXPECT_LT(drift, 1e-9) << "dt " << dt;
    }
    o.hhtAlpha = -0.1;
    o.dt = 1e-3;
    const double hht = energyDrift(model, y0, o, 2.0);
    EXPECT_GT(hht, 1e-4);  // high modes are damped out
    SolverOptions rk4;
    rk4.method = Method::Rk4;
    rk4.dt = 2e-4;
    SolverOptions bdf;
    bdf.method = Method::CvodeBdf;
    bdf.rtol = 1e-8, bdf.atol = 1e-12;
    SolverOptions dp;
    dp.method = Method::Dopri5;
    dp.rtol = 1e-8, dp.atol = 1e-12;
    const double rk4Drift = energyDrift(model, y0, rk4, 2.0), dpDrift = energyDrift(model, y0, dp, 2.0),
                 bdfDrift = energyDrift(model, y0, bdf, 2.0);
    std::printf("energy drift over 2 s: hht(-0.1, 1e-3) %.1e, rk4(2e-4) %.1e, dopri5(1e-8) %.1e, cvode-bdf(1e-8) %.1e\n",
                hht, rk4Drift, dpDrift, bdfDrift);
    EXPECT_LT(rk4Drift, hht);  // ordering on this case: Newmark < RK4 at a fine step < HHT
}

// RK4 just below its stability limit 2√2/ω_max runs; just above it is refused before the run,
// naming the limit and the remedy; without the check it diverges and the cause is numerical.
TEST(Stability, Rk4LimitIsEnforcedAndDiagnosed) {
    const Model model = freeLink(6);
    const Mode top = modeOf(model, -1);
    const double limit = rk4StabilityLimit(highestFrequency(model));
    EXPECT_NEAR(highestFrequency(model), top.omega, 1e-6 * top.omega);
    RunControl control;
    const Eigen::VectorXd y0 = test::stateOf(top.shape, Eigen::VectorXd::Zero(top.shape.size()));
    control.initialState.assign(y0.data(), y0.data() + y0.size());
    const TimeGrid grid{0.5, 0.005};
    SolverOptions o;
    o.method = Method::Rk4;
    o.dt = 0.98 * limit;
    EXPECT_EQ(integrate(model, o, grid, control).status, RunStatus::Ok);
    o.dt = 1.02 * limit;
    const RunResult refused = integrate(model, o, grid, control);
    EXPECT_EQ(refused.status, RunStatus::Failed);
    EXPECT_EQ(refused.cause, FailureCause::ExplicitStepTooLarge);
    EXPECT_NE(refused.message.find("stability limit"), std::string::npos) << refused.message;
    EXPECT_NE(refused.message.find("Remedy"), std::string::npos) << refused.message;
    o.checkStability = false;
    o.dt = 1.1 * limit;
    const RunResult diverged = integrate(model, o, {5.0, 0.005}, control);
    EXPECT_EQ(diverged.status, RunStatus::Diverged);
    EXPECT_EQ(diverged.cause, FailureCause::ExplicitStepTooLarge) << diverged.message;
    EXPECT_NE(diverged.message.find("numerical instability"), std::string::npos) << diverged.message;
}

struct AgreementCase {
    const char* name;
    std::vector<std::string> overrides;
    double tolerance;  // of each trace's peak
};

class AgreementTest : public ::testing::TestWithParam<AgreementCase> {};

// Every method reproduces the WII traces of RK4 at a small step over the first 8 s (the
// spin-up, the largest deflections).
TEST_P(AgreementTest, MatchesRk4OnSpinUp) {
    const AgreementCase c = GetParam();
    std::vector<std::string> base = {"time.end=8.0"};
    const Scene refScene = loadScene(test::scenePath("spinup.toml"), {"time.end=8.0", "solver.method=\"rk4\"", "solver.dt=1e-4"});
    std::vector<std::string> overrides = base;
    overrides.insert(overrides.end(), c.overrides.begin(), c.overrides.end());
    const Scene scene = loadScene(test::scenePath("spinup.toml"), overrides);
    const Model model(scene.model);
    const RunResult ref = integrate(model, refScene.solver, refScene.time);
    const RunResult r = integrate(model, scene.solver, scene.time);
    ASSERT_EQ(r.status, RunStatus::Ok) << r.message;
    ASSERT_EQ(r.samples.size(), ref.samples.size());
    double peak[4] = {0, 0, 0, 0}, err[4] = {0, 0, 0, 0};
    for (size_t k = 0; k < r.samples.size(); ++k) {
        const TipDisplacement &a = r.samples[k].tip, &b = ref.samples[k].tip;
        const double av[4] = {a.U2, a.U3, a.theta, a.U}, bv[4] = {b.U2, b.U3, b.theta, b.U};
        for (int j = 0; j < 4; ++j) {
            peak[j] = std::max(peak[j], std::abs(bv[j]));
            err[j] = std::max(err[j], std::abs(av[j] - bv[j]));
        }
    }
    for (int j = 0; j < 4; ++j) EXPECT_LT(err[j], c.tolerance * peak[j]) << c.name << " trace " << j;
}

INSTANTIATE_TEST_SUITE_P(
    Methods, AgreementTest,
    ::testing::Values(AgreementCase{"dopri5", {"solver.method=\"dopri5\"", "solver.rtol=1e-9", "solver.atol=1e-12"}, 1e-6},
                      AgreementCase{"newmark", {"solver.method=\"newmark\"", "solver.dt=2.5e-4"}, 1e-5},
                      AgreementCase{"hht", {"solver.method=\"newmark\"", "solver.dt=2.5e-4", "solver.hht_alpha=-0.05"}, 1e-4},
                      AgreementCase{"bdf2", {"solver.method=\"cvode-bdf\"", "solver.max_order=2", "solver.rtol=1e-9", "solver.atol=1e-9"}, 1e-4},
                      AgreementCase{"arkode", {"solver.method=\"arkode-dirk\"", "solver.rtol=1e-9", "solver.atol=1e-9"}, 1e-5},
                      AgreementCase{"gauss6", {"solver.method=\"gauss6\"", "solver.dt=0.025", "solver.rtol=1e-7", "solver.atol=1e-9"}, 1e-6},
                      AgreementCase{"radau5", {"solver.method=\"radau5\"", "solver.dt=0.025", "solver.rtol=1e-7", "solver.atol=1e-9"}, 1e-5},
                      AgreementCase{"bdf_difference", {"solver.method=\"cvode-bdf\"", "solver.jacobian=\"difference\"", "solver.rtol=1e-9", "solver.atol=1e-12"}, 1e-6}),
    [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace rfem

namespace rfem {
namespace {

// The modal method with every mode is the full model; with fewer it is exact for motions in
// the kept modes (static-linear free vibration of the lowest mode).
TEST(Modal, AllModesReproduceTheFullModelAndKeptModesAreExact) {
    const Scene full = loadScene(test::scenePath("spinup.toml"),
                                 {"time.end=3.0", "solver.method=\"dopri5\"", "solver.rtol=1e-10", "solver.atol=1e-12"});
    Scene modal = full;
    modal.solver.method = Method::Modal;
    modal.solver.modes = 36;
    const Model model(full.model);
    const RunResult a = integrate(model, full.solver, full.time), b = integrate(model, modal.solver, modal.time);
    ASSERT_EQ(b.status, RunStatus::Ok) << b.message;
    double err = 0.0, peak = 0.0;
    for (size_t k = 0; k < a.samples.size(); ++k) {
        err = std::max(err, std::abs(a.samples[k].tip.U2 - b.samples[k].tip.U2));
        peak = std::max(peak, std::abs(a.samples[k].tip.U2));
    }
    EXPECT_LT(err, 1e-7 * peak);

    const Model link = freeLink(6);
    const Mode lowest = modeOf(link, 0);
    SolverOptions o;
    o.method = Method::Modal;
    o.modes = 3;
    o.rtol = 1e-11, o.atol = 1e-14;
    EXPECT_LT(modalError(link, lowest, o, 3.0), 1e-7);
}

}  // namespace
}  // namespace rfem
