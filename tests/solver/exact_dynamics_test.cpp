// The exact variant as a whole: generalised forces against its energy, its difference-quotient
// Jacobian, its outputs for rigid turns, its linearisation, energy conservation over 100
// periods, and agreement with the paper's nonlinear model for small deflections.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "exact_sde.hpp"
#include "rfem/integrators.hpp"
#include "rotation_vector.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

Model exactPaperLink(SdeRotation measure, int n = 6) {
    ModelDefinition def;
    def.segments = test::paperSegments();
    def.n = n;
    def.variant = Variant::Exact;
    def.sdeRotation = measure;
    return Model(def);
}

// every property of the exact variant holds for both measures of the SDE rotation
class ExactDynamics : public ::testing::TestWithParam<SdeRotation> {
protected:
    std::string measureKey() const { return "model.sde_rotation=\"" + sdeRotationName(GetParam()) + "\""; }
};

// A state far from the small-angle range: rotations up to ~0.5 rad, rates of order 1
Eigen::VectorXd largeState(const Model& model, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::VectorXd y(model.stateSize());
    for (int i = 0; i < model.rfeCount(); ++i)
        for (int j = 0; j < 12; ++j) y[12 * i + j] = u(rng) * (j < 3 ? 0.01 : j < 6 ? 0.5 : 1.0);
    return y;
}

TEST_P(ExactDynamics, ElasticForcesAreTheGradientOfTheElasticEnergy) {
    const Model model = exactPaperLink(GetParam());
    std::mt19937 rng(21);
    const Eigen::VectorXd y = largeState(model, rng);
    Eigen::VectorXd q(model.dofs()), forces(model.dofs());
    for (int i = 0; i < model.rfeCount(); ++i) q.segment<6>(6 * i) = y.segment<6>(12 * i);
    model.elasticForces(q.data(), forces.data());
    const auto energy = [&](const Eigen::VectorXd& x) {
        const Eigen::VectorXd state = test::stateOf(x, Eigen::VectorXd::Zero(x.size()));
        return Eigen::VectorXd::Constant(1, model.energies(0.0, state.data()).elastic);
    };
    const Eigen::MatrixXd gradient = test::finiteDifferenceJacobian(energy, q, 1e-7).transpose();
    EXPECT_LT(test::relativeError(forces, gradient), 1e-6);
}

TEST_P(ExactDynamics, BlockJacobianEqualsTheDenseDifferenceQuotient) {
    // checks the colouring: every 12×12 block lands where it belongs, nothing is lost
    ModelDefinition def;
    def.segments = test::paperSegments();
    def.n = 7;
    def.variant = Variant::Exact;
    def.sdeRotation = GetParam();
    def.base = loadScene(test::scenePath("spinup.toml")).model.base;
    def.gravity = {0.0, 0.0, -9.81};
    const Model model(def);
    std::mt19937 rng(22);
    const Eigen::VectorXd y = largeState(model, rng);
    const double t = 7.3;
    const test::Linearisation lin = test::linearise(model, t, y);
    const auto rhs = [&](const Eigen::VectorXd& x) {
        Eigen::VectorXd f(x.size());
        model.stateDerivative(t, x.data(), f.data());
        return f;
    };
    const Eigen::MatrixXd dense = test::finiteDifferenceJacobian(rhs, y, 1e-6);
    EXPECT_LT(test::relativeError(lin.stateMatrix, dense), 1e-5);
}

TEST_P(ExactDynamics, RigidTurnsAboutTheFirstSpringGiveTheExactTipOutputsAndEnergy) {
    // RFEs 1..n turned together by R about the point of SDE 1: only SDE 1 deforms, by θ = the
    // angle about one axis and d = 0, and the tip moves as a rigid body would
    const Model model = exactPaperLink(GetParam());
    const int n = model.rfeCount();
    const double L = model.division().length;
    const SpringDampingElement& first = model.division().springs[0];
    const Eigen::Vector3d pivot(0.0, 0.0, first.x3e);
    for (double angle : {0.2, 1.0, 2.5}) {
        for (int axis : {0, 1, 2}) {
            // X-Y-Z angles keep θ2 within ±π/2: beyond, the output θ (the third angle of R_n)
            // and the euler-xyz measure flip to the equivalent angles with θ1 = θ3 = π
            const bool flipped = axis == 1 && angle > 1.5;
            if (GetParam() == SdeRotation::EulerXyz && flipped) continue;
            const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
            Eigen::VectorXd q(6 * n);
            for (int i = 1; i <= n; ++i) {
                const Eigen::Vector3d c(0.0, 0.0, model.division().elements[i].x3c);
                q.segment<3>(6 * (i - 1)) = pivot + R * (c - pivot) - c;
                q.segment<3>(6 * (i - 1) + 3) = angle * Eigen::Vector3d::Unit(axis);
            }
            const TipDisplacement tip = model.tipDisplacement(q.data());
            const Eigen::Vector3d tip0(0.0, 0.0, L), u = pivot + R * (tip0 - pivot) - tip0;
            EXPECT_NEAR(tip.U2, -u[0], 1e-12);
            EXPECT_NEAR(tip.U3, -u[1], 1e-12);
            EXPECT_NEAR(tip.U, u[2], 1e-12);
            if (!flipped) {
                EXPECT_NEAR(tip.theta, axis == 2 ? angle : 0.0, 1e-12);
            }
            const Eigen::VectorXd y = test::stateOf(q, Eigen::VectorXd::Zero(6 * n));
            const double expected = 0.5 * first.k[axis] * angle * angle;
            EXPECT_NEAR(model.energies(0.0, y.data()).elastic, expected, 1e-12 * expected);
        }
    }
}

TEST_P(ExactDynamics, LinearisationAtRestIsThePapersOnTheBaseAtRest) {
    // without base rotation the paper's linearised model is exact to first order: same M, K
    ModelDefinition def;
    def.segments = test::paperSegments();
    def.n = 6;
    def.gravity = {0.3, -9.81, 1.0};
    def.variant = Variant::Exact;
    def.sdeRotation = GetParam();
    const Model exact(def);
    def.variant = Variant::StaticLinear;
    const Model linear(def);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(exact.stateSize());
    EXPECT_LT(test::relativeError(test::linearise(exact, 0.0, zero).stateMatrix,
                                  test::linearise(linear, 0.0, zero).stateMatrix),
              1e-6);
    Eigen::VectorXd a(exact.stateSize()), b(exact.stateSize());
    exact.stateDerivative(0.0, zero.data(), a.data());
    linear.stateDerivative(0.0, zero.data(), b.data());
    EXPECT_LT(test::relativeError(a, b), 1e-14);  // gravity alike
}

TEST_P(ExactDynamics, ConservesEnergyOverOneHundredPeriodsWithTheBaseAtRest) {
    // a stubby cantilever keeps ω_max/ω_1 small; flung by the velocity of its two lowest
    // modes (bending in both planes) into tip deflections of ~25 % of L, it must keep T + V to
    // the integration tolerance
    Segment s;
    s.length = 1.0;
    s.F = 1e-2, s.J1 = 8.3e-6, s.J2 = 6.1e-6, s.kappa = 1.2e-5;
    ModelDefinition def;
    def.segments = {s};
    def.n = 4;
    def.variant = Variant::Exact;
    def.sdeRotation = GetParam();
    const Model model(def);
    const Eigen::VectorXd invSqrtM = test::massVector(model).cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd K = test::probedStiffness(model);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> modes(invSqrtM.asDiagonal() * K * invSqrtM.asDiagonal());
    Eigen::VectorXd velocity = Eigen::VectorXd::Zero(model.dofs());
    for (int k = 0; k < 2; ++k) {
        const Eigen::VectorXd shape = invSqrtM.cwiseProduct(modes.eigenvectors().col(k));
        const TipDisplacement tip = model.tipDisplacement(Eigen::VectorXd(1e-9 * shape).data());
        const double scale = 0.25 * s.length / (1e9 * std::hypot(tip.U2, tip.U3));
        velocity += std::sqrt(modes.eigenvalues()[k]) * scale * shape;
    }
    RunControl control;
    const Eigen::VectorXd y0 = test::stateOf(Eigen::VectorXd::Zero(model.dofs()), velocity);
    control.initialState.assign(y0.data(), y0.data() + y0.size());
    const double omega1 = std::sqrt(modes.eigenvalues()[0]), periods = 100.0, end = periods * 2.0 * M_PI / omega1;
    SolverOptions options;
    options.method = Method::Dopri5;
    options.rtol = 1e-8;
    options.atol = 1e-8;
    const RunResult r = integrate(model, options, {end, end / 2000.0}, control);
    ASSERT_EQ(r.status, RunStatus::Ok) << r.message;
    const double E0 = r.samples.front().energy.kinetic + r.samples.front().energy.elastic;
    double drift = 0.0, maxElastic = 0.0, maxDeflection = 0.0;
    for (const Sample& smp : r.samples) {
        drift = std::max(drift, std::abs(smp.energy.kinetic + smp.energy.elastic - E0) / E0);
        maxElastic = std::max(maxElastic, smp.energy.elastic / E0);
        maxDeflection = std::max(maxDeflection, std::hypot(smp.tip.U2, smp.tip.U3) / s.length);
    }
    std::printf("energy drift over %.0f periods: %.2e (elastic share up to %.2f, tip deflection up to %.2f L; "
                "%ld steps, ω_1 %.0f rad/s, ω_max %.0f rad/s)\n",
                periods, drift, maxElastic, maxDeflection, r.stats.steps, omega1, highestFrequency(model));
    EXPECT_LT(drift, 100.0 * options.rtol);  // measured 3e-8
    EXPECT_GT(maxElastic, 0.5);     // the energy does slosh between T and V
    EXPECT_GT(maxDeflection, 0.2);  // far beyond the small-angle range
}

// On the moving base the link's energy T + V (in {0}, RFEs 1..n) changes by the work the clamp
// does through SDE 1: P = −(f·v_0 + τ·ω_0), with (f, τ) the wrench of SDE 1 on RFE 0 and
// (v_0, ω_0) RFE 0's absolute velocity. Checked on the full WII spin-up, deflections ~0.35 m.
TEST_P(ExactDynamics, WorkOfTheClampBalancesTheEnergyOnTheMovingBase) {
    Scene scene = loadScene(test::scenePath("spinup.toml"), {"model.variant=\"exact\"", "time.end=12.0",
                                                             "time.output_dt=0.002", measureKey()});
    scene.solver.method = Method::Rk4;
    scene.solver.dt = 2e-4;
    const Model model(scene.model);
    RunControl control;
    control.keepStates = true;
    const RunResult r = integrate(model, scene.solver, scene.time, control);
    ASSERT_EQ(r.status, RunStatus::Ok) << r.message;
    const LinkDivision& div = model.division();
    const RigidElement& clamp = div.elements[0];
    const Eigen::Vector3d clampInertia(clamp.h2 + clamp.h3, clamp.h1 + clamp.h3, clamp.h1 + clamp.h2);
    std::vector<double> energy, power;
    for (const Sample& smp : r.samples) {
        const BasePose base = model.basePose(smp.t);
        const Eigen::Matrix3d R0 = base.A0.topLeftCorner<3, 3>();
        const Eigen::Matrix3d W = R0.transpose() * base.A0dot.topLeftCorner<3, 3>();
        const Eigen::Vector3d omega(W(2, 1), W(0, 2), W(1, 0));  // of {r}, in {r} axes
        const Eigen::Vector3d x0(0.0, 0.0, clamp.x3c);
        const Eigen::Vector3d v0 = R0.transpose() * base.A0dot.topRightCorner<3, 1>() + omega.cross(x0);
        const double* q = smp.y.data();
        const Eigen::Vector3d phi(q[3], q[4], q[5]);
        ElementVelocity vel1;
        vel1.v = Eigen::Vector3d(q[6], q[7], q[8]);
        vel1.w = rightJacobian(phi) * Eigen::Vector3d(q[9], q[10], q[11]);
        const ExactSdeWrenches w = exactSdeWrenches(div.springs[0], ElementPose{},
                                                    elementPose(rotationOfVector(phi), Eigen::Vector3d(q[0], q[1], q[2])),
                                                    ElementVelocity{}, vel1, false, GetParam());
        power.push_back(-(w.onL.force.dot(v0) + w.onL.torque.dot(omega)));
        const double clampKinetic = 0.5 * clamp.m * v0.squaredNorm() + 0.5 * omega.dot(clampInertia.cwiseProduct(omega));
        energy.push_back(smp.energy.kinetic - clampKinetic + smp.energy.elastic);
    }
    // ∫P dt by Simpson's rule over pairs of output intervals, against the change of T + V
    const double h = scene.time.outputInterval;
    double work = 0.0, worst = 0.0, scale = 0.0;
    for (size_t k = 2; k < power.size(); k += 2) {
        work += h / 3.0 * (power[k - 2] + 4.0 * power[k - 1] + power[k]);
        worst = std::max(worst, std::abs(energy[k] - energy[0] - work));
        scale = std::max(scale, std::abs(energy[k] - energy[0]));
    }
    std::printf("clamp work against ΔE over 12 s of WII: worst mismatch %.3e J of ΔE up to %.3e J\n", worst, scale);
    EXPECT_GT(scale, 100.0);  // the spin-up does pump energy into the link
    EXPECT_LT(worst, 1e-9 * scale);  // measured 1e-12
}

// A cantilever of n = 9 held as an open regular polygon (80 % of a circle) by the tip moment
// that closes 80 %, then loaded with the full 2πEJ1/L: it rolls up into the closed circle.
// Started with unwrapped rotation vectors (RFE i turned by 32° i), RFEs 6 and 7 turn on past the
// 225° where their rotation vectors are re-expressed and every method restarts; damped, the
// link settles with its tip on the clamp.
std::vector<double> openPolygonState(const Model& model, double fraction) {
    const LinkDivision& div = model.division();
    const int n = div.n;
    const double delta = div.delta, beta = fraction * 2.0 * M_PI / n;
    std::vector<double> y(model.stateSize(), 0.0);
    Eigen::Vector3d point(0.0, 0.0, 0.5 * delta);  // SDE i's point
    for (int i = 1; i <= n; ++i) {
        const Eigen::Matrix3d R = Eigen::AngleAxisd(i * beta, Eigen::Vector3d::UnitX()).toRotationMatrix();
        const double half = i < n ? 0.5 * delta : 0.25 * delta;  // RFE n is half as long
        const Eigen::Vector3d centre = point + R * Eigen::Vector3d(0.0, 0.0, half);
        const Eigen::Vector3d u = centre - Eigen::Vector3d(0.0, 0.0, div.elements[i].x3c);
        const Eigen::Vector3d phi = i * beta * Eigen::Vector3d::UnitX();
        for (int j = 0; j < 3; ++j) {
            y[12 * (i - 1) + j] = u[j];
            y[12 * (i - 1) + 3 + j] = phi[j];
        }
        point += R * Eigen::Vector3d(0.0, 0.0, delta);
    }
    return y;
}

TEST_P(ExactDynamics, RollsUpIntoACircleThroughTheRotationVectorSwitch) {
    const double L = 2.0;
    const Segment seg = test::uniformSegment(L);
    ModelDefinition def;
    def.segments = {seg};
    def.n = 9;
    def.variant = Variant::Exact;
    def.sdeRotation = GetParam();
    def.rayleigh = {30.0, 2e-4};
    def.loads.push_back({L, Eigen::Vector3d::Zero(), Eigen::Vector3d(2.0 * M_PI * seg.E * seg.J1 / L, 0.0, 0.0)});
    const Model model(def);
    RunControl control;
    control.initialState = openPolygonState(model, 0.8);
    for (const char* method : {"cvode-bdf", "newmark"}) {
        SolverOptions options;
        options.method = test::methodNamed(method);
        options.dt = 1e-4;
        options.rtol = 1e-8;
        options.atol = 1e-10;
        options.maxOrder = 2;
        const RunResult r = integrate(model, options, {3.0, 0.01}, control);
        ASSERT_EQ(r.status, RunStatus::Ok) << method << ": " << r.message;
        EXPECT_GE(r.stats.reparametrizations, 1) << method;
        const TipDisplacement& tip = r.samples.back().tip;
        // u = tip − (0, 0, L): closed, the tip is back on the clamp at the origin
        const double gap = std::hypot(tip.U2, tip.U3, tip.U + L);
        std::printf("%s: %ld re-expressions, final gap %.2e L, %ld steps\n", method, r.stats.reparametrizations,
                    gap / L, r.stats.steps);
        EXPECT_LT(gap, 1e-6 * L) << method;
    }
}

// The shipped demo: from straight, the step moment curls the link into the closed circle.
TEST_P(ExactDynamics, RollUpSceneClosesTheCircle) {
    const Scene scene = loadScene(test::scenePath("roll_up.toml"), {measureKey()});
    const RunResult r = integrate(Model(scene.model), scene.solver, scene.time);
    ASSERT_EQ(r.status, RunStatus::Ok) << r.message;
    const double L = 2.0;
    const TipDisplacement& tip = r.samples.back().tip;
    EXPECT_LT(std::hypot(tip.U2, tip.U3, tip.U + L), 1e-6 * L);
    EXPECT_GE(r.stats.reparametrizations, 1);
}

// WII with the spin rate scaled: the difference between the exact and the paper's nonlinear
// model is of higher order in the deflection, so it shrinks faster than the deflection.
struct SpinUpDifference {
    double peakU2 = 0, peakTheta = 0, dU2 = 0, dTheta = 0;
};

SpinUpDifference spinUpDifference(double rate, const std::string& measureKey) {
    const std::string r = "base.joints[1].profile.rate=" + std::to_string(rate);
    SpinUpDifference d;
    RunResult runs[2];
    int k = 0;
    for (const char* variant : {"model.variant=\"nonlinear\"", "model.variant=\"exact\""}) {
        Scene scene = loadScene(test::scenePath("spinup.toml"), {r, variant, measureKey});
        scene.solver.method = Method::Rk4;
        scene.solver.dt = 2e-4;
        runs[k] = integrate(Model(scene.model), scene.solver, scene.time);
        EXPECT_EQ(runs[k].status, RunStatus::Ok) << runs[k].message;
        ++k;
    }
    for (size_t i = 0; i < runs[0].samples.size() && i < runs[1].samples.size(); ++i) {
        const TipDisplacement &a = runs[0].samples[i].tip, &b = runs[1].samples[i].tip;
        d.peakU2 = std::max(d.peakU2, std::abs(a.U2));
        d.peakTheta = std::max(d.peakTheta, std::abs(a.theta));
        d.dU2 = std::max(d.dU2, std::abs(a.U2 - b.U2));
        d.dTheta = std::max(d.dTheta, std::abs(a.theta - b.theta));
    }
    return d;
}

TEST_P(ExactDynamics, AgreesWithTheNonlinearModelForSmallDeflections) {
    const SpinUpDifference fast = spinUpDifference(1.0, measureKey()), slow = spinUpDifference(0.1, measureKey());
    std::printf("Ω = 1: ΔU2 %.3e of %.3e m, Δθ %.3e of %.3e rad; Ω = 0.1: ΔU2 %.3e of %.3e m, Δθ %.3e of %.3e rad\n",
                fast.dU2, fast.peakU2, fast.dTheta, fast.peakTheta, slow.dU2, slow.peakU2, slow.dTheta, slow.peakTheta);
    // the difference grows as the cube of the deflection (measured: ×920–950 for ×10, both
    // measures); at n = 6 the rotation vector is 1.1e-4 of the peak θ away, euler-xyz 0.55e-4
    EXPECT_LT(slow.dU2, 2e-4 * slow.peakU2);
    EXPECT_LT(slow.dTheta, 2e-4 * slow.peakTheta);
    EXPECT_GT(fast.dU2 / slow.dU2, 300.0);
    EXPECT_GT(fast.dTheta / slow.dTheta, 300.0);
}

TEST_P(ExactDynamics, ScenesAcceptTheVariantButNotTheModalMethod) {
    const Scene s = loadScene(test::scenePath("spinup.toml"), {"model.variant=\"exact\"", measureKey()});
    EXPECT_EQ(s.model.variant, Variant::Exact);
    EXPECT_EQ(s.model.sdeRotation, GetParam());
    try {
        loadScene(test::scenePath("spinup.toml"), {"model.variant=\"exact\"", "solver.method=\"modal\""});
        FAIL() << "modal with the exact variant was accepted";
    } catch (const SceneError& e) {
        EXPECT_EQ(e.key(), "solver.method");
        EXPECT_NE(std::string(e.what()).find("exact"), std::string::npos) << e.what();
    }
}

using test::measureName;

INSTANTIATE_TEST_SUITE_P(Measures, ExactDynamics, ::testing::Values(SdeRotation::RotationVector, SdeRotation::EulerXyz),
                         measureName);

TEST(ExactDynamicsBaseMotion, ModelsEvaluatedInTurnOnOneThreadKeepTheirOwnBase) {
    // the base motion is kept per stage time and model (exact_dynamics.cpp): two models whose
    // bases spin at different rates, their right-hand sides at the same times in turn, each as it
    // is alone (a memo keyed by the time alone, or by the model's address, would mix them up);
    // a copy of a model is the same model
    ModelDefinition a = loadScene(test::scenePath("spinup.toml"), {"model.variant=\"exact\""}).model, b = a;
    b.base.joints[1].profile.rate = 2.0;
    const Model modelA(a), modelB(b), copyOfA = modelA;
    std::vector<double> y(static_cast<size_t>(modelA.stateSize()));
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    for (double& v : y) v = u(rng);
    auto rhs = [&](const Model& m, double t) {
        std::vector<double> out(y.size());
        m.stateDerivative(t, y.data(), out.data());
        return out;
    };
    const std::vector<double> aloneA = rhs(Model(a), 3.0), aloneB = rhs(Model(b), 3.0);
    ASSERT_GT(std::abs(aloneA[6] - aloneB[6]), 1e-3);  // the bases differ where it shows
    for (int round = 0; round < 3; ++round)
        for (double t : {3.0, 3.0, 1.0}) {
            if (t == 3.0) {
                EXPECT_EQ(rhs(modelA, t), aloneA);
                EXPECT_EQ(rhs(modelB, t), aloneB);
                EXPECT_EQ(rhs(copyOfA, t), aloneA);
            } else {
                EXPECT_EQ(rhs(modelB, t), rhs(Model(b), t));
            }
        }
}

TEST(ExactDynamicsScene, RotationVectorIsTheDefaultMeasure) {
    EXPECT_EQ(loadScene(test::scenePath("spinup.toml"), {"model.variant=\"exact\""}).model.sdeRotation,
              SdeRotation::RotationVector);
}

}  // namespace
}  // namespace rfem
