// The method registry (methods.hpp): names round-trip, every row has a factory that runs, the
// stability radii of the explicit methods hold for the integrators themselves, and the lists
// the tools show are the registry's.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "rfem/simulation.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

TEST(MethodRegistry, NamesRoundTripAndAreUnique) {
    std::set<std::string> seen;
    for (const MethodInfo& row : methodRegistry()) {
        Method parsed;
        ASSERT_TRUE(parseMethod(row.name, parsed)) << row.name;
        EXPECT_EQ(parsed, row.method);
        EXPECT_EQ(methodName(row.method), row.name);
        EXPECT_TRUE(seen.insert(row.name).second) << row.name;
        EXPECT_NE(std::string(row.summary), "");
    }
    EXPECT_EQ(methodNames().size(), methodRegistry().size());
    Method m;
    EXPECT_FALSE(parseMethod("euler", m));
    EXPECT_EQ(methodNamesOtherThan(Method::Modal).find("modal"), std::string::npos);
    for (const VariantInfo& v : variantRegistry()) {
        Variant parsed;
        ASSERT_TRUE(parseVariant(v.name, parsed));
        EXPECT_EQ(parsed, v.variant);
    }
    for (const std::string& j : jacobianNames()) {
        JacobianKind k;
        ASSERT_TRUE(parseJacobian(j, k));
        EXPECT_EQ(jacobianName(k), j);
    }
}

// Every row has a factory: each method runs a short spin-up (and the loader takes its name).
TEST(MethodRegistry, EveryMethodRuns) {
    for (const MethodInfo& row : methodRegistry()) {
        const double dt = row.stepUse == StepUse::FixedSpanningOutputs ? 0.02 : 1e-4;
        const Scene s = loadScene(test::scenePath("spinup.toml"),
                                  {"time.end=0.1", "beam.n=3", std::string("solver.method=") + row.name,
                                   "solver.dt=" + std::to_string(dt)});
        EXPECT_EQ(s.solver.method, row.method);
        const RunResult r = integrate(Model(s.model), s.solver, s.time);
        EXPECT_EQ(r.status, RunStatus::Ok) << row.name << ": " << r.message;
        EXPECT_GT(r.stats.steps, 0) << row.name;
    }
}

// The registry's radius against the stability polynomial of each method on the imaginary axis.
TEST(MethodRegistry, StabilityRadiiBoundTheAmplificationOnTheImaginaryAxis) {
    const auto rk4 = [](std::complex<double> z) { return 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0; };
    const auto dopri5 = [&](std::complex<double> z) { return rk4(z) + std::pow(z, 5) / 120.0 + std::pow(z, 6) / 600.0; };
    const double r4 = methodInfo(Method::Rk4).stabilityRadius, r5 = methodInfo(Method::Dopri5).stabilityRadius;
    for (double y = 0.0; y <= r4; y += r4 / 1000) EXPECT_LE(std::abs(rk4({0.0, y})), 1.0 + 1e-12) << y;
    EXPECT_GT(std::abs(rk4({0.0, 1.01 * r4})), 1.0);
    for (double y = 0.0; y <= r5; y += r5 / 1000) EXPECT_LE(std::abs(dopri5({0.0, y})), 1.0 + 1e-12) << y;
    EXPECT_GT(std::abs(dopri5({0.0, 1.05 * r5})), 1.0);
}

// ... and on the link, with the integrators: the stiffest mode stays bounded just below the
// limit and grows (or overflows) above it. (dopri5's limit was 3.3/ω_max: there it grows 1e97-fold
// in 400 steps.)
TEST(MethodRegistry, ExplicitLimitsHoldOnTheStiffestMode) {
    const Scene s = loadScene(test::scenePath("spinup.toml"), {"beam.n=3", "model.variant=static-linear"});
    const Model model(s.model);
    const NaturalModes modes = naturalModes(model, model.dofs());
    const double omega = modes.omega[model.dofs() - 1];
    std::vector<double> y0(static_cast<size_t>(model.stateSize()), 0.0);
    for (int i = 0; i < model.dofs(); ++i) y0[static_cast<size_t>(12 * (i / 6) + i % 6)] = 1e-9 * modes.shapes(i, model.dofs() - 1);
    for (Method m : {Method::Rk4, Method::Dopri5}) {
        for (double factor : {0.98, 1.5}) {
            SolverOptions o = s.solver;
            o.method = m;
            o.fixedStep = true;
            o.checkStability = false;
            o.dt = factor * methodInfo(m).stabilityRadius / omega;
            const double interval = 400 * o.dt;
            Simulation sim(model, o, interval, 0.0, y0);
            sim.advanceTo(interval);
            // the amplitude of the mode: q² + (q̇/ω)², summed (y interleaves q and q̇ per RFE)
            double before = 0.0, after = 0.0;
            for (size_t k = 0; k < y0.size(); ++k) {
                const double scale = (k % 12) < 6 ? 1.0 : 1.0 / omega;
                before += std::pow(scale * y0[k], 2), after += std::pow(scale * sim.state()[k], 2);
            }
            const double growth = std::sqrt(after / before);
            if (factor < 1.0)
                EXPECT_LT(growth, 1.01) << methodName(m) << " at " << factor << " × its limit";
            else
                EXPECT_FALSE(growth < 2.0) << growth << ": " << methodName(m) << " at " << factor << " × its limit";
        }
    }
}

}  // namespace
}  // namespace rfem
