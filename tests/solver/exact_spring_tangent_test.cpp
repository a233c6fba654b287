// The turning spring tangent T of the exact variant (exact_spring_tangent.hpp): the change of
// the full Jacobian between two states turned against each other is T's change, up to the soft
// terms T leaves out, for both measures of the SDE rotation; and with it the collocation
// methods' Newton iteration on WII keeps one Jacobian for most of the run, as on the paper's model.
#include <gtest/gtest.h>

#include "exact_spring_tangent.hpp"
#include "rfem/integrators.hpp"
#include "rotation_vector.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

Model exactLink(SdeRotation measure) {
    ModelDefinition def;
    def.segments = test::paperSegments();
    def.n = 6;
    def.variant = Variant::Exact;
    def.sdeRotation = measure;
    def.base = loadScene(test::scenePath("spinup.toml")).model.base;
    def.gravity = {0.0, 0.0, -9.81};
    return Model(def);
}

// A state with rotations φ_i, the centres placed so that every SDE's d is `stretch` (as the
// stiff springs keep it, nearly zero), and rates of order 1
Eigen::VectorXd consistentState(const Model& model, const std::vector<Eigen::Vector3d>& phi, double stretch,
                                std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const LinkDivision& div = model.division();
    Eigen::VectorXd y(model.stateSize());
    Eigen::Vector3d uPrev = Eigen::Vector3d::Zero();
    Eigen::Matrix3d turnPrev = Eigen::Matrix3d::Zero();
    for (int i = 1; i <= div.n; ++i) {
        const SpringDampingElement& s = div.springs[i - 1];
        const Eigen::Vector3d etaL(s.etaL[0], s.etaL[1], s.etaL[2]), etaP(s.etaP[0], s.etaP[1], s.etaP[2]);
        const Eigen::Matrix3d turn = turnOfVector(phi[i - 1]);
        const Eigen::Vector3d ui = uPrev + turnPrev * etaL - turn * etaP + stretch * Eigen::Vector3d(u(rng), u(rng), u(rng));
        y.segment<3>(12 * (i - 1)) = ui;
        y.segment<3>(12 * (i - 1) + 3) = phi[i - 1];
        for (int j = 6; j < 12; ++j) y[12 * (i - 1) + j] = u(rng);
        uPrev = ui;
        turnPrev = turn;
    }
    return y;
}

// rotations φ_i growing along the link to `size` rad (random directions and sizes within it)
std::vector<Eigen::Vector3d> growingRotations(int n, double size, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Eigen::Vector3d> phi(n);
    for (int i = 0; i < n; ++i) phi[i] = size * (i + 1) / n * Eigen::Vector3d(u(rng), u(rng), u(rng));
    return phi;
}

BlockJacobian zeroJacobian(int n) {
    BlockJacobian J;
    J.lower.assign(n, Eigen::Matrix<double, 12, 12>::Zero());
    J.diag = J.upper = J.lower;
    return J;
}

class SpringTangent : public ::testing::TestWithParam<SdeRotation> {};

TEST_P(SpringTangent, CarriesTheJacobiansChangeAsTheElementsTurn) {
    const Model model = exactLink(GetParam());
    const int n = model.rfeCount();
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Eigen::Vector3d> phiA(n), phiB(n);
    for (int i = 0; i < n; ++i) {
        phiA[i] = 0.4 * (i + 1) / n * Eigen::Vector3d(u(rng), u(rng), u(rng));
        phiB[i] = phiA[i] + 0.02 * Eigen::Vector3d(u(rng), u(rng), u(rng));  // turned by ~0.02 rad
    }
    const Eigen::VectorXd yA = consistentState(model, phiA, 1e-7, rng);
    const Eigen::VectorXd yB = consistentState(model, phiB, 1e-7, rng);
    BlockJacobian jA, jB;
    model.stateJacobian(1.0, yA.data(), jA);
    model.stateJacobian(1.0, yB.data(), jB);
    BlockJacobian t = zeroJacobian(n);
    addExactSpringTangent(model, yB.data(), 1.0, t);
    addExactSpringTangent(model, yA.data(), -1.0, t);
    const Eigen::MatrixXd change = test::denseJacobian(jB) - test::denseJacobian(jA);
    const double missed = (change - test::denseJacobian(t)).norm() / change.norm();
    // measured 0.6 %: the soft terms (stresses times second derivatives, the rigid-body terms)
    EXPECT_LT(missed, 0.02);
    // a turn of 0.02 rad changes the Jacobian by a good part of itself (frozen, it misses that)
    EXPECT_GT(change.norm(), 0.01 * test::denseJacobian(jA).norm());
}

// The dampers' forces are exactly −Bᵀ diag(c_d, k_d) B q̇ (their rates are B q̇), so T's q̇ columns
// carry exactly what Kelvin–Voigt damping adds to the Jacobian's (the rigid-body terms, the same
// with and without dampers, cancel); undamped, T has no q̇ columns at all.
TEST_P(SpringTangent, CarriesTheDampersVelocityColumnsExactly) {
    Model undamped = exactLink(GetParam());
    ModelDefinition def = undamped.definition();
    for (auto& segment : def.segments) segment.retardation = 2e-3;
    const Model damped(def);
    const int n = damped.rfeCount();
    std::mt19937 rng(11);
    const Eigen::VectorXd y = consistentState(damped, growingRotations(n, 0.5, rng), 1e-6, rng);
    BlockJacobian jd, ju, td = zeroJacobian(n), tu = zeroJacobian(n);
    damped.stateJacobian(1.0, y.data(), jd);
    undamped.stateJacobian(1.0, y.data(), ju);
    addExactSpringTangent(damped, y.data(), 1.0, td);
    addExactSpringTangent(undamped, y.data(), 1.0, tu);
    Eigen::MatrixXd rateColumns = Eigen::MatrixXd::Zero(12 * n, 12 * n);  // selects the q̇ columns
    for (int i = 0; i < n; ++i) rateColumns.block<6, 6>(12 * i + 6, 12 * i + 6).setIdentity();
    const Eigen::MatrixXd change = (test::denseJacobian(jd) - test::denseJacobian(ju)) * rateColumns;
    ASSERT_GT(change.norm(), 1e-3 * test::denseJacobian(jd).norm());
    EXPECT_LT(((test::denseJacobian(td) - test::denseJacobian(tu)) * rateColumns - change).norm(), 1e-9 * change.norm());
    EXPECT_EQ((test::denseJacobian(tu) * rateColumns).norm(), 0.0);
}

// The turn's one-pass form: J's q̈ rows from base's plus the tangent, the same bits as a copy of
// them and addExactSpringTangent, with dampers (q̇ columns) and without; J's kinematic rows kept
TEST_P(SpringTangent, SetIsTheCopyAndTheSumInOnePass) {
    for (double retardation : {0.0, 2e-3}) {
        ModelDefinition def = exactLink(GetParam()).definition();
        for (auto& segment : def.segments) segment.retardation = retardation;
        const Model model(def);
        const int n = model.rfeCount();
        std::mt19937 rng(13);
        const Eigen::VectorXd y = consistentState(model, growingRotations(n, 0.5, rng), 1e-6, rng);
        BlockJacobian base, set, expected;
        model.stateJacobian(1.0, y.data(), base);
        set = base;
        for (auto part : {&BlockJacobian::lower, &BlockJacobian::diag, &BlockJacobian::upper})
            for (auto& block : set.*part) block.bottomRows<6>().setConstant(7.0);  // stale q̈ rows
        expected = base;
        addExactSpringTangent(model, y.data(), 1.0, expected);
        setExactSpringTangent(model, y.data(), 1.0, base, set);
        // upper[n − 1] and lower[0] are reached by no SDE and left as they were
        set.upper[n - 1] = expected.upper[n - 1], set.lower[0] = expected.lower[0];
        EXPECT_EQ(test::denseJacobian(set), test::denseJacobian(expected)) << "retardation " << retardation;
        // the same through kept q̈ rows, as the collocation methods keep J − T: into them
        // (base − T), and from them back (+ T), bit for bit the whole-block forms
        AccelerationRows kept;
        setExactSpringTangent(model, y.data(), -1.0, base, kept);
        BlockJacobian soft = base;
        addExactSpringTangent(model, y.data(), -1.0, soft);
        ASSERT_EQ(kept.diag.size(), soft.diag.size());
        for (size_t k = 0; k < soft.diag.size(); ++k) {
            EXPECT_EQ(kept.diag[k], soft.diag[k].bottomRows<6>()) << k;
            EXPECT_EQ(kept.lower[k], soft.lower[k].bottomRows<6>()) << k;
            EXPECT_EQ(kept.upper[k], soft.upper[k].bottomRows<6>()) << k;
        }
        BlockJacobian turned = base, turnedWhole = base;
        setExactSpringTangent(model, y.data(), 1.0, kept, turned);
        setExactSpringTangent(model, y.data(), 1.0, soft, turnedWhole);
        EXPECT_EQ(test::denseJacobian(turned), test::denseJacobian(turnedWhole)) << "retardation " << retardation;
    }
}

using test::measureName;

INSTANTIATE_TEST_SUITE_P(Measures, SpringTangent, ::testing::Values(SdeRotation::RotationVector, SdeRotation::EulerXyz),
                         measureName);

// Before the turning blocks were kept apart, radau5 at dt 25 ms on the exact WII refreshed the
// Jacobian at 153 of 1200 steps (gauss6 at dt 50 ms: 561 of 603) and shortened steps; the
// paper's model needs 9 at gauss6's 600. Now radau5 keeps one for the whole spin-up.
TEST(ExactNewton, Radau5KeepsItsJacobianOverTheSpinUp) {
    for (const char* measure : {"rotation-vector", "euler-xyz"}) {
        const Scene scene = loadScene(test::scenePath("spinup.toml"),
                                      {"model.variant=exact", std::string("model.sde_rotation=") + measure, "time.end=15",
                                       "solver.method=radau5", "solver.dt=0.025"});
        const Model model(scene.model);
        const RunResult r = integrate(model, scene.solver, scene.time);
        ASSERT_EQ(r.status, RunStatus::Ok) << measure;
        EXPECT_EQ(r.stats.steps, 600);
        EXPECT_LE(r.stats.jacobianEvaluations, 3) << measure;
        EXPECT_LE(r.stats.rejectedSteps, 30) << measure;
        EXPECT_LE(r.stats.newtonIterations, 2.5 * r.stats.steps) << measure;
    }
}

// A turned radau5 matrix that contracted slower than kRefreshRate (but faster than 0.7) is
// turned again at the next step rather than replaced by a full Jacobian
// (CollocationMethod::slowTurnRate): with full Jacobians there (the rate at 0.25) WII took 59
// at dt 90 ms and 68 at n = 60, dt 50 ms (now 34 and 20), for Newton iterations within 3 %
// (912 and 1507; now 935 and 1508).
TEST(ExactNewton, Radau5TurnsASlowTurnedMatrixAgainInsteadOfAFullJacobian) {
    struct Case {
        const char* n;
        const char* dt;
        int maxJacobians;
        double maxIterationsPerStep;
    };
    for (const Case& c : {Case{"6", "0.09", 40, 2.85}, Case{"60", "0.05", 25, 2.55}}) {
        const Scene scene = loadScene(test::scenePath("spinup.toml"),
                                      {"model.variant=exact", "solver.method=radau5", std::string("solver.dt=") + c.dt,
                                       std::string("beam.n=") + c.n});
        const Model model(scene.model);
        const RunResult r = integrate(model, scene.solver, scene.time);
        ASSERT_EQ(r.status, RunStatus::Ok) << c.n;
        EXPECT_LE(r.stats.jacobianEvaluations, c.maxJacobians) << c.n;
        EXPECT_LE(r.stats.newtonIterations, c.maxIterationsPerStep * r.stats.steps) << c.n;
    }
}

// gauss6 damps nothing, so on the exact variant the stiff modes keep a numerical oscillation at
// the step's frequency that the turning springs pump; the collocation polynomial continued
// through the step's end missed the next stages by it (at n = 6: 161 Jacobians; at n = 24: 318,
// 3575 iterations and 30 shortened steps). From the last stages alone the steps stay whole and
// the Jacobians few (9 and 12; the paper's model 9 and 20).
TEST(ExactNewton, Gauss6PredictsTheStagesFromTheLastStagesNotTheStepsEnd) {
    for (const char* n : {"6", "24"}) {
        const Scene scene = loadScene(test::scenePath("spinup.toml"), {"model.variant=exact", std::string("beam.n=") + n});
        ASSERT_EQ(scene.solver.method, Method::Gauss6);
        const Model model(scene.model);
        const RunResult r = integrate(model, scene.solver, scene.time);
        ASSERT_EQ(r.status, RunStatus::Ok) << n;
        EXPECT_EQ(r.stats.steps, 600) << n << ": no step shortened";
        EXPECT_LE(r.stats.jacobianEvaluations, 25) << n;
        EXPECT_LE(r.stats.newtonIterations, 3.0 * r.stats.steps) << n;
    }
}

}  // namespace
}  // namespace rfem
