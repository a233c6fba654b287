// The exact variant's own in-plane equations (planar_exact.cpp) against the full exact model
// (exact_dynamics.cpp, the independent computation): the right-hand side equals the full one's
// in-plane rows at random in-plane states with large rotations, for both planes and both SDE
// rotation measures, with the base moving in the plane, gravity, a point load, SDE and
// Rayleigh dampers; so do the output samples' energies; the reduced Jacobian equals the full
// Jacobian's in-plane rows and columns and the difference quotients of the reduced right-hand
// side; and a planar run of the uniform spin-up equals the full run with the scene's method.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "exact_spring_tangent.hpp"
#include "rfem/simulation.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

// Kane's uniform beam spun up about axis 2 of {r} (the scene) or, with the clamp turned about
// axis 3, about axis 1; n odd (a phantom RFE in the view), gravity and a load in the plane,
// dampers. normal = the plane's normal axis (0 or 1).
ModelDefinition spunBeam(int normal, const std::string& measure) {
    Scene s = loadScene(test::scenePath("uniform_spinup.toml"),
                        {"beam.n=7", "model.variant=exact", "model.sde_rotation=" + measure});
    ModelDefinition& m = s.model;
    PointLoad load;
    load.x3 = 5.3;
    if (normal == 0) {
        // {r}'s axes in joint frame 1: r1 = z1 (the spin axis), r2 = −y1, r3 = x1 (radial)
        Eigen::Matrix4d toR = Eigen::Matrix4d::Identity();
        toR.topLeftCorner<3, 3>() << 0.0, 0.0, 1.0, 0.0, -1.0, 0.0, 1.0, 0.0, 0.0;
        m.base.lastToBase = toR;
        m.segments[0].e = 0.01;  // the shear-centre offset lies along axis 2, in this plane
        load.force = Eigen::Vector3d(0.0, 1.5, -2.0);
        load.moment = Eigen::Vector3d(0.7, 0.0, 0.0);
    } else {
        load.force = Eigen::Vector3d(1.5, 0.0, -2.0);
        load.moment = Eigen::Vector3d(0.0, 0.7, 0.0);
    }
    m.gravity = Eigen::Vector3d(9.81, -3.0, 0.0);  // normal to z0, the spin axis: in the plane
    m.loads = {load};
    m.segments[0].retardation = 2e-3;
    m.rayleigh.alpha = 0.3, m.rayleigh.beta = 1e-4;
    return m;
}

std::array<int, 3> keptOf(int normal) { return normal == 1 ? std::array<int, 3>{0, 2, 4} : std::array<int, 3>{1, 2, 3}; }

// a reduced state with large in-plane rotations (up to ±2.8 rad) whose neighbours differ by
// up to `spread` rad, translations of centimetres, rates of order one
std::vector<double> randomInPlaneState(const Model& view, std::mt19937& rng, double spread) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int n = view.rfeCount();
    std::vector<double> y(static_cast<size_t>(view.stateSize()), 0.0);
    double angle = 0.0;
    for (int i = 0; i < n; ++i) {
        double* q = y.data() + 12 * (i / 2) + 3 * (i % 2);
        angle = std::clamp(angle + spread * u(rng), -2.8, 2.8);
        q[0] = 0.05 * u(rng), q[1] = 0.02 * u(rng), q[2] = angle;
        q[6] = u(rng), q[7] = 0.3 * u(rng), q[8] = 2.0 * u(rng);
    }
    return y;
}

TEST(PlanarExact, RightHandSideIsTheFullModelsInPlaneRows) {
    for (int normal = 0; normal <= 1; ++normal)
        for (const char* measure : {"rotation-vector", "euler-xyz"}) {
            const Model full(spunBeam(normal, measure));
            const Model view = full.planarView(normal);
            std::mt19937 rng(17 + normal);
            for (int trial = 0; trial < 6; ++trial) {
                // neighbours up to 1.2 rad apart: within the Euler angles' ±π/2 of θ2
                const std::vector<double> y = randomInPlaneState(view, rng, trial < 3 ? 0.2 : 1.2);
                std::vector<double> yFull(static_cast<size_t>(full.stateSize())), fFull(yFull.size());
                std::vector<double> fView(y.size()), fBack(y.size());
                view.embedPlanar(y.data(), yFull.data());
                for (double t : {0.0, 4.0, 11.0, 20.0}) {
                    full.stateDerivative(t, yFull.data(), fFull.data());
                    view.stateDerivative(t, y.data(), fView.data());
                    view.projectPlanar(fFull.data(), fBack.data());
                    // per RFE and row kind (rates, translational, rotational accelerations)
                    for (int i = 0; i < full.rfeCount(); ++i)
                        for (int part = 0; part < 3; ++part) {
                            const int at = 12 * (i / 2) + 3 * (i % 2);
                            double scale = 0.0, worst = 0.0;
                            const std::array<int, 3> rows = part == 0   ? std::array<int, 3>{at, at + 1, at + 2}
                                                            : part == 1 ? std::array<int, 3>{at + 6, at + 7, at + 7}
                                                                        : std::array<int, 3>{at + 8, at + 8, at + 8};
                            for (int r : rows)
                                scale = std::max(scale, std::abs(fBack[r])),
                                worst = std::max(worst, std::abs(fView[r] - fBack[r]));
                            EXPECT_LE(worst, 1e-12 * std::max(scale, 1.0))
                                << "normal " << normal << ", " << measure << ", trial " << trial << ", t " << t << ", RFE "
                                << i << ", part " << part;
                        }
                    double largest = 0.0;
                    for (double f : fBack) largest = std::max(largest, std::abs(f));
                    EXPECT_GT(largest, 100.0);  // the stiff springs are loaded: the check means something
                }
            }
        }
}

TEST(PlanarExact, RelativeRotationBeyondAHalfTurnIsWrappedAsTheRotationVector) {
    // neighbours 3.5 rad apart: the full model's log Q is the difference less 2π
    const Model full(spunBeam(1, "rotation-vector"));
    const Model view = full.planarView(1);
    std::mt19937 rng(3);
    std::vector<double> y = randomInPlaneState(view, rng, 0.1);
    y[12 * 1 + 2] = y[12 * 0 + 3 + 2] + 3.5;  // RFE 2 against RFE 1
    std::vector<double> yFull(static_cast<size_t>(full.stateSize())), fFull(yFull.size()), fView(y.size()), fBack(y.size());
    view.embedPlanar(y.data(), yFull.data());
    full.stateDerivative(2.0, yFull.data(), fFull.data());
    view.stateDerivative(2.0, y.data(), fView.data());
    view.projectPlanar(fFull.data(), fBack.data());
    double worst = 0.0, scale = 0.0;
    for (size_t k = 0; k < y.size(); ++k)
        worst = std::max(worst, std::abs(fView[k] - fBack[k])), scale = std::max(scale, std::abs(fBack[k]));
    EXPECT_LE(worst, 1e-12 * scale);
}

// the state index of RFE i's in-plane slot j (0..2 q, 3..5 q̇) on the view (two RFEs per
// 12-block) and on the full model (kept: the in-plane components of q_i)
int reducedIndex(int i, int j) { return 12 * (i / 2) + 3 * (i % 2) + (j < 3 ? j : 3 + j); }
int fullIndex(const std::array<int, 3>& kept, int i, int j) { return 12 * i + (j < 3 ? kept[j] : 6 + kept[j - 3]); }

// the spun beam, its planar view, a random reduced state and the same state embedded in the full one
struct EmbeddedState {
    Model full, view;
    std::array<int, 3> kept;
    std::vector<double> y, yFull;
};
EmbeddedState embeddedState(int normal, const char* measure, unsigned seed) {
    Model full(spunBeam(normal, measure));
    Model view = full.planarView(normal);
    std::mt19937 rng(seed);
    std::vector<double> y = randomInPlaneState(view, rng, 0.5);
    std::vector<double> yFull(static_cast<size_t>(full.stateSize()));
    view.embedPlanar(y.data(), yFull.data());
    return {std::move(full), std::move(view), keptOf(normal), std::move(y), std::move(yFull)};
}

TEST(PlanarExact, JacobianIsTheFullJacobiansInPlaneBlockAndTheReducedDerivative) {
    for (int normal = 0; normal <= 1; ++normal)
        for (const char* measure : {"rotation-vector", "euler-xyz"}) {
            const EmbeddedState e = embeddedState(normal, measure, 29);
            const Model& view = e.view;
            const double t = 7.0;
            BlockJacobian Jv, Jf;
            view.stateJacobian(t, e.y.data(), Jv);
            e.full.stateJacobian(t, e.yFull.data(), Jf);
            ASSERT_EQ(Jv.rfesPerBlock, 2);
            const Eigen::MatrixXd Dv = test::denseJacobian(Jv), Df = test::denseJacobian(Jf);
            const int n = e.full.rfeCount(), size = view.stateSize();
            auto whole = [&](int i, int j) { return fullIndex(e.kept, i, j); };
            // row by row, against the row's largest entry (the stiff translational rows' entries
            // are ~1e8, the rotational ones' far smaller)
            const Eigen::MatrixXd quotient = test::finiteDifferenceJacobian(
                [&](const Eigen::VectorXd& x) {
                    Eigen::VectorXd f(size);
                    view.stateDerivative(t, x.data(), f.data());
                    return f;
                },
                Eigen::Map<const Eigen::VectorXd>(e.y.data(), size), 1e-6);
            double worstFull = 0.0, worstQuotient = 0.0, largest = 0.0;
            for (int r = 0; r < n; ++r)
                for (int a = 0; a < 6; ++a) {
                    double rowScale = 0.0, rowFull = 0.0, rowQuotient = 0.0;
                    for (int c = 0; c < n; ++c)
                        for (int b = 0; b < 6; ++b) {
                            const double f = Df(whole(r, a), whole(c, b)), v = Dv(reducedIndex(r, a), reducedIndex(c, b));
                            rowScale = std::max(rowScale, std::abs(f));
                            rowFull = std::max(rowFull, std::abs(f - v));
                            rowQuotient = std::max(rowQuotient, std::abs(quotient(reducedIndex(r, a), reducedIndex(c, b)) - v));
                        }
                    ASSERT_GT(rowScale, 0.0);
                    largest = std::max(largest, rowScale);
                    worstFull = std::max(worstFull, rowFull / rowScale);
                    worstQuotient = std::max(worstQuotient, rowQuotient / rowScale);
                }
            ASSERT_GT(largest, 1e3);
            // the full Jacobian's rotational kinetic terms are difference quotients themselves
            EXPECT_LE(worstFull, 1e-9) << "normal " << normal << ", " << measure;
            EXPECT_LE(worstQuotient, 1e-7) << "normal " << normal << ", " << measure;
            // the phantom's rows (n odd): q̇ = v and q̈ = 0
            const int phantom = 12 * (n / 2);
            for (int j = 0; j < 3; ++j)
                for (int c = 0; c < size; ++c) {
                    EXPECT_EQ(Dv(phantom + 3 + j, c), c == phantom + 9 + j ? 1.0 : 0.0);
                    EXPECT_EQ(Dv(phantom + 9 + j, c), 0.0);
                }
        }
}

// The turning tangent on the view (planar_exact.cpp) against the full model's
// (exact_spring_tangent.cpp) at the embedded state: the in-plane rows and columns
TEST(PlanarExact, TurningTangentIsTheFullTangentsInPlaneBlock) {
    for (int normal = 0; normal <= 1; ++normal)
        for (const char* measure : {"rotation-vector", "euler-xyz"}) {
            const EmbeddedState e = embeddedState(normal, measure, 31);
            using Block = Eigen::Matrix<double, 12, 12>;
            BlockJacobian Tv, Tf;
            const int n = e.full.rfeCount(), blocks = (n + 1) / 2;
            Tv.lower.assign(blocks, Block::Zero()), Tv.diag.assign(blocks, Block::Zero()), Tv.upper.assign(blocks, Block::Zero());
            Tv.rfesPerBlock = 2;
            Tf.lower.assign(n, Block::Zero()), Tf.diag.assign(n, Block::Zero()), Tf.upper.assign(n, Block::Zero());
            addExactSpringTangent(e.view, e.y.data(), 1.0, Tv);
            addExactSpringTangent(e.full, e.yFull.data(), 1.0, Tf);
            const Eigen::MatrixXd Dv = test::denseJacobian(Tv), Df = test::denseJacobian(Tf);
            double worst = 0.0, scale = 0.0, velocityScale = 0.0;
            for (int r = 0; r < n; ++r)
                for (int c = 0; c < n; ++c)
                    for (int a = 0; a < 6; ++a)
                        for (int b = 0; b < 6; ++b) {
                            const double f = Df(fullIndex(e.kept, r, a), fullIndex(e.kept, c, b)),
                                         v = Dv(reducedIndex(r, a), reducedIndex(c, b));
                            worst = std::max(worst, std::abs(f - v)), scale = std::max(scale, std::abs(f));
                            if (b >= 3) velocityScale = std::max(velocityScale, std::abs(f));
                        }
            ASSERT_GT(scale, 1e3);
            ASSERT_GT(velocityScale, 0.0);  // the dampers' part is there too
            EXPECT_LE(worst, 1e-12 * scale) << "normal " << normal << ", " << measure;
        }
}

// The output samples' energies of a planar exact run (planar_exact.cpp) against the full
// model's exactEnergies on the same full state; also with {r} tilted on the joint (the spin
// not about n: the formula holds for any base motion)
TEST(PlanarExact, InPlaneEnergiesAreTheFullModelsEnergies) {
    std::mt19937 tilts(41);
    for (int normal = 0; normal <= 1; ++normal)
        for (const char* measure : {"rotation-vector", "euler-xyz", "tilted"}) {
            const bool tilted = std::string(measure) == "tilted";
            ModelDefinition definition = spunBeam(normal, tilted ? "rotation-vector" : measure);
            if (tilted) definition.base.lastToBase.topLeftCorner<3, 3>() *= test::randomRotation(tilts);
            const Model full(definition);
            const Model view = full.planarView(normal);
            std::mt19937 rng(37);
            for (int trial = 0; trial < 3; ++trial) {
                const std::vector<double> y = randomInPlaneState(view, rng, 0.3 * (trial + 1));
                std::vector<double> yFull(static_cast<size_t>(full.stateSize()));
                view.embedPlanar(y.data(), yFull.data());
                for (double t : {0.0, 3.7, 11.0, 20.0}) {
                    const Energies a = full.energies(t, yFull.data()), b = full.inPlaneEnergies(t, yFull.data(), normal);
                    ASSERT_GT(a.kinetic, 0.0);
                    ASSERT_GT(a.elastic, 0.0);
                    EXPECT_NEAR(b.kinetic, a.kinetic, 1e-12 * a.kinetic) << "normal " << normal << ", " << measure << ", t " << t;
                    EXPECT_NEAR(b.elastic, a.elastic, 1e-12 * a.elastic) << "normal " << normal << ", " << measure << ", t " << t;
                }
            }
        }
}

// the uniform spin-up itself (30 s, n = 20, gauss6 dt 20 ms) exact, planar against full: the
// same equations to the Newton tolerances
TEST(PlanarExact, PlanarSpinUpEqualsTheFullOneWithTheScenesMethod) {
    const Scene full = loadScene(test::scenePath("uniform_spinup.toml"), {"model.variant=exact"});
    const Scene planar = loadScene(test::scenePath("uniform_spinup.toml"), {"model.variant=exact", "model.coordinates=planar"});
    const RunResult a = integrate(Model(full.model), full.solver, full.time);
    const RunResult b = integrate(Model(planar.model), planar.solver, planar.time);
    ASSERT_EQ(a.status, RunStatus::Ok) << a.message;
    ASSERT_EQ(b.status, RunStatus::Ok) << b.message;
    ASSERT_EQ(a.samples.size(), b.samples.size());
    double peakU2 = 0.0, peakU = 0.0, u2 = 0.0, u = 0.0;
    for (size_t k = 0; k < a.samples.size(); ++k) {
        peakU2 = std::max(peakU2, std::abs(a.samples[k].tip.U2)), peakU = std::max(peakU, std::abs(a.samples[k].tip.U));
        u2 = std::max(u2, std::abs(a.samples[k].tip.U2 - b.samples[k].tip.U2));
        u = std::max(u, std::abs(a.samples[k].tip.U - b.samples[k].tip.U));
    }
    EXPECT_GT(peakU2, 0.5);
    EXPECT_LE(u2, 1e-8 * peakU2);
    EXPECT_LE(u, 1e-8 * std::max(peakU2, peakU));
}

}  // namespace
}  // namespace rfem
