// solver.method = "static" (equilibrium_solve.cpp): the equilibrium of a cantilever under a tip
// load is the RFEM division's exact static deflection, computed here from the segment data by
// the statics of the chain of rigid elements (each SDE carries the tip force and its moment;
// its compliances add up), for one uniform segment and for the paper's two segments; gravity
// with the base frozen at t = 0; one output row; buckling and limit points fail clearly.
#include <gtest/gtest.h>

#include <cmath>

#include "rfem/simulation.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

// A horizontal cantilever (no base joints: {r} = {0}) with a point load at the tip.
std::string cantileverScene(const std::string& variant, int n, const std::string& force, const std::string& moment,
                            const std::string& segments) {
    return "title = \"cantilever\"\n[time]\nend = 1.0\noutput_dt = 0.01\n[beam]\nn = " + std::to_string(n) + "\n" +
           segments + "[model]\nvariant = \"" + variant + "\"\n[solver]\nmethod = \"static\"\nrtol = 1e-10\natol = 1e-14\n" +
           "[[loads]]\nx3 = " + std::to_string(8.0) + "\nforce = " + force + "\nmoment = " + moment + "\n";
}

const std::string kUniform =
    "[[beam.segments]]\nlength = 8.0\nE = 6.8950e10\nG = 2.6519e10\nrho = 2766.67\nF = 7.30e-5\nJ1 = 8.2181e-9\n"
    "J2 = 4.8746e-9\nkappa = 2.433e-11\na1 = 3.174\na2 = 1.52\n";
// the paper's link, with the shear-centre offset of segment 2
const std::string kPaper =
    "[[beam.segments]]\nlength = 2.6666666666666667\nE = 6.8950e10\nG = 2.6519e10\nrho = 2766.67\nF = 3.84e-4\n"
    "J1 = 1.5e-7\nJ2 = 1.5e-7\nkappa = 2.2e-7\na1 = 2.09\na2 = 2.09\n"
    "[[beam.segments]]\nlength = 5.3333333333333333\nE = 6.8950e10\nG = 2.6519e10\nrho = 2766.67\nF = 7.30e-5\n"
    "J1 = 8.2181e-9\nJ2 = 4.8746e-9\nkappa = 2.433e-11\na1 = 3.174\na2 = 1.52\ne = 0.01875\n";

RunResult solve(const Scene& s) { return integrate(Model(s.model), s.solver, s.time); }

// The exact RFEM deflection of the tip along axis 1 and 2 under a tip force P, from the segment
// data: SDE i at s_i = (i − ½)Δ stands for [(i−1)Δ, iΔ] (inside one segment for these n) with
// k = EJ/Δ, c = GF/(aΔ), k3 = Gκ/Δ. It carries the force P and the moment P(L − s_i) (and, for
// a force along 1 at the centroid, the torque e P about its shear centre offset by e along 2):
// rotations Δφ = M/k turn the rest of the link about the SDE point, shears Δx = P/c add.
struct ChainCompliance {
    double u1 = 0.0, u2 = 0.0;  // [m/N]
};
ChainCompliance chainCompliance(const std::vector<Segment>& segments, int n) {
    double L = 0.0;
    for (const Segment& s : segments) L += s.length;
    const double delta = L / n;
    ChainCompliance c;
    for (int i = 1; i <= n; ++i) {
        const double s = (i - 0.5) * delta;
        double start = 0.0;
        const Segment* seg = &segments.back();
        for (const Segment& g : segments) {
            if (s < start + g.length) {
                seg = &g;
                break;
            }
            start += g.length;
        }
        const double arm = L - s;
        c.u1 += arm * arm * delta / (seg->E * seg->J2) + seg->a1 * delta / (seg->G * seg->F) +
                seg->e * seg->e * delta / (seg->G * seg->kappa);
        c.u2 += arm * arm * delta / (seg->E * seg->J1) + seg->a2 * delta / (seg->G * seg->F);
    }
    return c;
}

class StaticTipForce : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

// The check: to 1e-9 of the exact RFEM formula, in both planes, every variant of the
// paper (a tip force along one axis is the classical P L³/(3EJ)(1 − 1/(4n²)) + a P L/(GF)).
TEST_P(StaticTipForce, GivesTheDivisionsExactDeflection) {
    const auto [variant, n] = GetParam();
    const double P = 0.2;  // N: 0.8 mm (1e-4 L), the paper's variants' range
    const Scene s1 = parseScene(cantileverScene(variant, n, "[0.2, 0.0, 0.0]", "[0.0, 0.0, 0.0]", kUniform), "c1");
    const Scene s2 = parseScene(cantileverScene(variant, n, "[0.0, 0.2, 0.0]", "[0.0, 0.0, 0.0]", kUniform), "c2");
    const Segment& g = s1.model.segments[0];
    const double L = 8.0;
    const double beam1 = P * std::pow(L, 3) / (3 * g.E * g.J2) * (1.0 - 1.0 / (4.0 * n * n)) + g.a1 * P * L / (g.G * g.F);
    const double beam2 = P * std::pow(L, 3) / (3 * g.E * g.J1) * (1.0 - 1.0 / (4.0 * n * n)) + g.a2 * P * L / (g.G * g.F);
    const ChainCompliance c = chainCompliance(s1.model.segments, n);
    EXPECT_NEAR(c.u1 * P, beam1, 1e-12 * beam1);  // the chain's sum is the closed form
    const RunResult r1 = solve(s1), r2 = solve(s2);
    ASSERT_EQ(r1.status, RunStatus::Ok) << r1.message;
    ASSERT_EQ(r2.status, RunStatus::Ok) << r2.message;
    ASSERT_EQ(r1.samples.size(), 1u);  // one output row, at t = 0
    EXPECT_EQ(r1.samples[0].t, 0.0);
    EXPECT_NEAR(-r1.samples[0].tip.U2, beam1, 1e-9 * beam1) << variant;  // U2 = −u1
    EXPECT_NEAR(-r2.samples[0].tip.U3, beam2, 1e-9 * beam2) << variant;  // U3 = −u2
    EXPECT_LT(r1.stats.equilibriumResidual, 1e-9 * P);
    EXPECT_GT(r1.stats.newtonIterations, 0);
}

INSTANTIATE_TEST_SUITE_P(Variants, StaticTipForce,
                         ::testing::Combine(::testing::Values("static-linear", "linear", "static-nonlinear", "nonlinear"),
                                            ::testing::Values(3, 8, 40)));

// Two segments with a shear-centre offset: the chain's sum, with the torque e·P twisting the
// thin segment, to 1e-9.
TEST(StaticEquilibrium, PaperLinkGivesTheChainsExactDeflection) {
    for (int n : {6, 12}) {
        const Scene s1 = parseScene(cantileverScene("static-linear", n, "[0.2, 0.0, 0.0]", "[0.0, 0.0, 0.0]", kPaper), "p1");
        const Scene s2 = parseScene(cantileverScene("static-linear", n, "[0.0, 0.2, 0.0]", "[0.0, 0.0, 0.0]", kPaper), "p2");
        const ChainCompliance c = chainCompliance(s1.model.segments, n);
        const RunResult r1 = solve(s1), r2 = solve(s2);
        ASSERT_EQ(r1.status, RunStatus::Ok) << r1.message;
        EXPECT_NEAR(-r1.samples[0].tip.U2, 0.2 * c.u1, 1e-9 * 0.2 * c.u1) << n;
        EXPECT_NEAR(-r2.samples[0].tip.U3, 0.2 * c.u2, 1e-9 * 0.2 * c.u2) << n;
    }
}

// The exact variant's finite rotations change the answer at second order in the deflection only.
TEST(StaticEquilibrium, ExactVariantAgreesAtSmallLoads) {
    const int n = 12;
    const Scene s = parseScene(cantileverScene("exact", n, "[0.002, 0.0, 0.0]", "[0.0, 0.0, 0.0]", kUniform), "e");
    const double expected = 0.002 * chainCompliance(s.model.segments, n).u1;
    const RunResult r = solve(s);
    ASSERT_EQ(r.status, RunStatus::Ok) << r.message;
    EXPECT_NEAR(-r.samples[0].tip.U2, expected, 1e-5 * expected);
}

// Gravity on a moving base: the base is frozen in its pose at t = 0 (WI's coiled arm), and the
// equilibrium is that of K q = Q there (the static-linear variant's at t = 0).
TEST(StaticEquilibrium, GravityWithTheBaseFrozenAtTheStart) {
    const Scene s = loadScene(test::scenePath("deployment.toml"),
                              {"solver.method=static", "model.variant=linear", "model.gravity=[0.0, 0.0, -9.81]"});
    const RunResult r = solve(s);
    ASSERT_EQ(r.status, RunStatus::Ok) << r.message;
    ModelDefinition def = s.model;
    def.variant = Variant::StaticLinear;
    const Model reference(def);
    const Eigen::VectorXd q = test::staticDeflection(reference, 0.0);
    const TipDisplacement tip = reference.tipDisplacement(q.data());
    EXPECT_GT(std::abs(tip.U2) + std::abs(tip.U3), 1e-4);  // the link does sag
    EXPECT_NEAR(r.samples[0].tip.U2, tip.U2, 1e-9 * std::abs(tip.U2) + 1e-15);
    EXPECT_NEAR(r.samples[0].tip.U3, tip.U3, 1e-9 * std::abs(tip.U3) + 1e-15);
}

// An axial compression above Euler's π²EJ/(4L²) (with a small side load): the straight branch
// is unstable, and the run fails with the cause named; below it, it converges.
TEST(StaticEquilibrium, BucklingFailsClearly) {
    const Scene base = parseScene(cantileverScene("nonlinear", 20, "[0.0, 0.0, 0.0]", "[0.0, 0.0, 0.0]", kUniform), "b");
    const Segment& g = base.model.segments[0];
    const double critical = M_PI * M_PI * g.E * g.J2 / (4.0 * 64.0);
    for (double factor : {0.8, 1.2}) {
        Scene s = base;
        s.model.loads[0].force = Eigen::Vector3d(1e-4 * critical, 0.0, -factor * critical);
        const RunResult r = solve(s);
        if (factor < 1.0) {
            EXPECT_EQ(r.status, RunStatus::Ok) << r.message;
        } else {
            EXPECT_EQ(r.status, RunStatus::Failed);
            EXPECT_TRUE(r.samples.empty());
            EXPECT_NE(r.message.find("buckl"), std::string::npos) << r.message;
        }
    }
}

// A side load far beyond what the small-angle model can carry: no equilibrium within its range.
TEST(StaticEquilibrium, LoadBeyondTheRangeFailsClearly) {
    const Scene s = parseScene(cantileverScene("static-nonlinear", 10, "[50.0, 0.0, 0.0]", "[0.0, 0.0, 0.0]", kUniform), "l");
    const RunResult r = solve(s);
    EXPECT_EQ(r.status, RunStatus::Failed);
    EXPECT_NE(r.message.find("no static equilibrium"), std::string::npos) << r.message;
}

// The Simulation API holds the equilibrium at every time (the viewer's use).
TEST(StaticEquilibrium, SimulationHoldsTheEquilibrium) {
    const Scene s = parseScene(cantileverScene("static-linear", 8, "[0.2, 0.0, 0.0]", "[0.0, 0.0, 0.0]", kUniform), "s");
    const Model model(s.model);
    Simulation sim(model, s.solver, s.time.outputInterval);
    sim.advanceTo(0.5);
    std::vector<double> q(static_cast<size_t>(model.dofs()));
    for (int i = 0; i < model.rfeCount(); ++i)
        for (int j = 0; j < 6; ++j) q[static_cast<size_t>(6 * i + j)] = sim.state()[static_cast<size_t>(12 * i + j)];
    const double expected = 0.2 * chainCompliance(s.model.segments, 8).u1;
    EXPECT_NEAR(-model.tipDisplacement(q.data()).U2, expected, 1e-9 * expected);
}

}  // namespace
}  // namespace rfem
