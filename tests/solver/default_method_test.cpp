// The default method of a scene that names none: gauss6, with its step proposed from the link's
// first natural period when the run starts (SolverOptions::proposeDt) if no dt is given either.
// Measured: a cantilever under a tip step load within 1.5e-4 of its peak of a fine reference.
#include <gtest/gtest.h>

#include <cmath>

#include "rfem/simulation.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

const std::string kCantilever = R"(title = "key-table cantilever"
[time]
end = 1.0
[beam]
n = 20
[[beam.segments]]
length = 8.0
E = 6.895e10
G = 2.6519e10
rho = 2766.67
F = 3.84e-4
J1 = 1.5e-7
J2 = 1.5e-7
kappa = 2.2e-7
[[loads]]
x3 = 8.0
force = [10.0, 0.0, 0.0]
)";

TEST(DefaultMethod, SceneWithoutSolverGetsGauss6WithAProposedStep) {
    const Scene s = parseScene(kCantilever, "c.toml");
    EXPECT_EQ(s.solver.method, Method::Gauss6);
    EXPECT_TRUE(s.solver.proposeDt);
    // written and read back: still no method or dt of its own
    EXPECT_TRUE(parseScene(sceneToToml(s), "w.toml").solver.proposeDt);
    // a method or a dt given: nothing proposed
    EXPECT_FALSE(parseScene(kCantilever, "c.toml", {"solver.method=cvode-bdf"}).solver.proposeDt);
    const Scene withDt = parseScene(kCantilever, "c.toml", {"solver.dt=0.02"});
    EXPECT_FALSE(withDt.solver.proposeDt);
    EXPECT_EQ(withDt.solver.method, Method::Gauss6);
    EXPECT_EQ(withDt.solver.dt, 0.02);
    // the shipped scenes all name their method and step: their results do not change
    for (const char* name : {"spinup.toml", "deployment.toml", "uniform_spinup.toml", "roll_up.toml"})
        EXPECT_FALSE(loadScene(test::scenePath(name)).solver.proposeDt) << name;
}

TEST(DefaultMethod, TheProposedStepIsAccurateOnAStepLoad) {
    const Scene s = parseScene(kCantilever, "c.toml");
    const Model model(s.model);
    const RunResult r = integrate(model, s.solver, s.time);
    ASSERT_EQ(r.status, RunStatus::Ok) << r.message;
    // 2π/ω1/200, rounded down to divide the output interval
    const double h = 2.0 * M_PI / lowestFrequency(model) / kDefaultStepsPerPeriod;
    const double expected = s.time.outputInterval / std::ceil(s.time.outputInterval / h - 1e-9);
    EXPECT_NEAR(r.stats.lastStepSize, expected, 1e-12);
    SolverOptions fine = s.solver;
    fine.proposeDt = false;
    fine.dt = 1e-3;
    const RunResult ref = integrate(model, fine, s.time);
    ASSERT_EQ(ref.samples.size(), r.samples.size());
    double peak = 0.0, error = 0.0;
    for (size_t k = 0; k < r.samples.size(); ++k) {
        peak = std::max(peak, std::abs(ref.samples[k].tip.U2));
        error = std::max(error, std::abs(r.samples[k].tip.U2 - ref.samples[k].tip.U2));
    }
    EXPECT_GT(peak, 0.3);
    EXPECT_LT(error, 1.5e-4 * peak);  // measured 3.9e-5 m of 0.32 m
}

}  // namespace
}  // namespace rfem
