// model.coordinates = "planar" (planar_condition.cpp, planar_reduction.cpp): on a planar scene
// the full model's out-of-plane coordinates stay at round-off, the reduced run's traces equal the
// full one's, its Jacobian is the derivative of its right-hand side, and the condition refuses
// the paper's link (shear-centre offset), an out-of-plane load, gravity and spin axis.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "rfem/simulation.hpp"
#include "rfem/validation.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

// Kane's uniform beam spun up in the plane normal to axis 2 of {r}; shortened for the tests
Scene uniformSpinUp(const std::vector<std::string>& more = {}) {
    std::vector<std::string> overrides = {"time.end=8", "beam.n=7"};  // odd n: a phantom RFE in the view
    overrides.insert(overrides.end(), more.begin(), more.end());
    return loadScene(test::scenePath("uniform_spinup.toml"), overrides);
}

using test::Peaks, test::peaksOf;

// max over time of |a − b| per in-plane trace, relative to b's peak
double largestRelativeDifference(const RunResult& a, const RunResult& b) {
    EXPECT_EQ(a.samples.size(), b.samples.size());
    const Peaks p = peaksOf(b);
    double worst = 0.0;
    for (size_t k = 0; k < std::min(a.samples.size(), b.samples.size()); ++k) {
        worst = std::max(worst, std::abs(a.samples[k].tip.U2 - b.samples[k].tip.U2) / p.U2);
        worst = std::max(worst, std::abs(a.samples[k].tip.U - b.samples[k].tip.U) / p.U);
    }
    return worst;
}

TEST(PlanarCoordinates, TheUniformSpinUpIsPlanarAboutAxisTwo) {
    const Scene s = uniformSpinUp();
    const PlanarMotion plane = planarMotion(s.model, s.time);
    EXPECT_EQ(plane.normalAxis, 1);
    EXPECT_TRUE(plane.problems.empty()) << describeProblems(plane.problems);
}

TEST(PlanarCoordinates, FullModelKeepsOutOfPlaneCoordinatesAtRoundOff) {
    for (const char* variant : {"nonlinear", "exact"}) {
        const Scene s = uniformSpinUp({std::string("model.variant=") + variant, "solver.method=radau5", "solver.dt=0.025"});
        const Model model(s.model);
        RunControl keep;
        keep.keepStates = true;
        const RunResult r = integrate(model, s.solver, s.time, keep);
        ASSERT_EQ(r.status, RunStatus::Ok) << r.message;
        double inPlane = 0.0, outOfPlane = 0.0;
        for (const Sample& sample : r.samples)
            for (int i = 0; i < model.rfeCount(); ++i)
                for (int j : {0, 2, 4, 6, 8, 10}) inPlane = std::max(inPlane, std::abs(sample.y[12 * i + j]));
        for (const Sample& sample : r.samples)
            for (int i = 0; i < model.rfeCount(); ++i)
                for (int j : {1, 3, 5, 7, 9, 11}) outOfPlane = std::max(outOfPlane, std::abs(sample.y[12 * i + j]));
        EXPECT_GT(inPlane, 1e-2) << variant;
        EXPECT_LE(outOfPlane, 1e-14 * inPlane) << variant << ": x2, φ1, φ3 and their rates";
    }
}

TEST(PlanarCoordinates, PlanarTracesEqualTheFullOnes) {
    // nonlinear with gauss6 (the scene's method) and exact with radau5; same method each pair
    const std::vector<std::vector<std::string>> cases = {
        {"model.variant=nonlinear"},
        {"model.variant=exact", "solver.method=radau5", "solver.dt=0.025"},
        {"model.variant=linear", "solver.method=newmark", "solver.dt=1e-3", "time.end=3"},
    };
    for (const std::vector<std::string>& c : cases) {
        std::vector<std::string> planarOverrides = c;
        planarOverrides.push_back("model.coordinates=planar");
        const Scene full = uniformSpinUp(c), planar = uniformSpinUp(planarOverrides);
        const Model fullModel(full.model), planarModel(planar.model);
        RunControl keep;
        keep.keepStates = true;
        const RunResult a = integrate(fullModel, full.solver, full.time, keep);
        const RunResult b = integrate(planarModel, planar.solver, planar.time, keep);
        ASSERT_EQ(a.status, RunStatus::Ok) << a.message;
        ASSERT_EQ(b.status, RunStatus::Ok) << b.message;
        // the same equations to the integrators' tolerance: only the order of operations differs
        EXPECT_LE(largestRelativeDifference(b, a), 1e-8) << c[0];
        // the reduced run's samples are full states with the out-of-plane ones zero
        ASSERT_EQ(b.samples.back().y.size(), static_cast<size_t>(fullModel.stateSize()));
        for (int i = 0; i < fullModel.rfeCount(); ++i) EXPECT_EQ(b.samples.back().y[12 * i + 1], 0.0);
        // the samples' energies (from the in-plane entries only) equal the full run's
        double peakKinetic = 0.0, peakElastic = 0.0, worstKinetic = 0.0, worstElastic = 0.0;
        for (const Sample& s : a.samples)
            peakKinetic = std::max(peakKinetic, s.energy.kinetic), peakElastic = std::max(peakElastic, s.energy.elastic);
        for (size_t k = 0; k < std::min(a.samples.size(), b.samples.size()); ++k) {
            worstKinetic = std::max(worstKinetic, std::abs(a.samples[k].energy.kinetic - b.samples[k].energy.kinetic));
            worstElastic = std::max(worstElastic, std::abs(a.samples[k].energy.elastic - b.samples[k].energy.elastic));
        }
        ASSERT_GT(peakKinetic, 0.0);
        ASSERT_GT(peakElastic, 0.0);
        EXPECT_LE(worstKinetic / peakKinetic, 1e-8) << c[0];
        EXPECT_LE(worstElastic / peakElastic, 1e-8) << c[0];
    }
}

// Issue 13's figure: the scene itself at n = 60 (30 s), gauss6 (its method) and radau5, each
// trace to 1e-8 of its own peak. Newton on each takes its own path within its tolerances, so
// they bound the difference: with the scene's atol 1e-10 m U (peak 0.25 mm) differs by ~2e-9 of
// its peak with gauss6 and U2 by ~2e-9 of its; at atol 1e-9 m U differed by 2.3e-8 (6e-12 m).
TEST(PlanarCoordinates, PlanarTracesEqualTheFullOnesAtSixtyRfes) {
    for (const char* method : {"gauss6", "radau5"}) {
        const std::vector<std::string> common = {"beam.n=60", std::string("solver.method=") + method};
        std::vector<std::string> planarOverrides = common;
        planarOverrides.push_back("model.coordinates=planar");
        const Scene full = loadScene(test::scenePath("uniform_spinup.toml"), common);
        const Scene planar = loadScene(test::scenePath("uniform_spinup.toml"), planarOverrides);
        const RunResult a = integrate(Model(full.model), full.solver, full.time);
        const RunResult b = integrate(Model(planar.model), planar.solver, planar.time);
        ASSERT_EQ(a.status, RunStatus::Ok) << a.message;
        ASSERT_EQ(b.status, RunStatus::Ok) << b.message;
        ASSERT_EQ(a.samples.size(), b.samples.size());
        const Peaks p = peaksOf(a);
        double u2 = 0.0, u = 0.0;
        for (size_t k = 0; k < a.samples.size(); ++k) {
            u2 = std::max(u2, std::abs(a.samples[k].tip.U2 - b.samples[k].tip.U2));
            u = std::max(u, std::abs(a.samples[k].tip.U - b.samples[k].tip.U));
        }
        EXPECT_GT(p.U2, 0.5) << method;
        EXPECT_LE(u2, 1e-8 * p.U2) << method;
        EXPECT_LE(u, 1e-8 * p.U) << method;
    }
}

TEST(PlanarCoordinates, InPlaneEnergiesAreTheEnergiesOfAnInPlaneState) {
    // random states with the out-of-plane entries zero, for either plane, at several base poses
    // of the spin-up: the in-plane formula against Model::energies on the same state; on the
    // uniform beam (n = 7: RFE pairs and a last one alone) and on WII's link at n = 8, whose SDE
    // points lie off the axis (the offset e)
    for (const Scene& scene : {uniformSpinUp(), loadScene(test::scenePath("spinup.toml"), {"beam.n=8"})}) {
        const Model model(scene.model);
        std::mt19937 rng(13);
        std::uniform_real_distribution<double> u(-0.05, 0.05);
        for (int normal = 0; normal <= 1; ++normal) {
            const std::array<int, 3> kept = normal == 1 ? std::array<int, 3>{0, 2, 4} : std::array<int, 3>{1, 2, 3};
            for (double t : {0.0, 3.7, 11.0, 20.0}) {
                std::vector<double> y(static_cast<size_t>(model.stateSize()), 0.0);
                for (int i = 0; i < model.rfeCount(); ++i)
                    for (int j : kept) y[static_cast<size_t>(12 * i + j)] = u(rng), y[static_cast<size_t>(12 * i + 6 + j)] = 10.0 * u(rng);
                const Energies full = model.energies(t, y.data()), inPlane = model.inPlaneEnergies(t, y.data(), normal);
                ASSERT_GT(full.kinetic, 0.0);
                ASSERT_GT(full.elastic, 0.0);
                EXPECT_NEAR(inPlane.kinetic, full.kinetic, 1e-13 * full.kinetic) << "normal " << normal << ", t " << t;
                EXPECT_NEAR(inPlane.elastic, full.elastic, 1e-13 * full.elastic) << "normal " << normal << ", t " << t;
            }
        }
    }
}

TEST(PlanarCoordinates, ReducedJacobianIsTheDerivativeOfTheReducedRightHandSide) {
    const Scene s = uniformSpinUp();
    const Model full(s.model);
    const Model view = full.planarView(1);
    ASSERT_EQ(view.stateSize(), 12 * 4);  // n = 7: four blocks, the last with a phantom
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1e-2, 1e-2);
    std::vector<double> y(static_cast<size_t>(view.stateSize()));
    for (double& v : y) v = u(rng);
    for (int s2 = 3; s2 < 6; ++s2) y[12 * 3 + s2] = 0.0, y[12 * 3 + 6 + s2] = 0.0;  // the phantom at rest
    BlockJacobian J;
    const double t = 7.0;
    view.stateJacobian(t, y.data(), J);
    const size_t size = y.size();
    std::vector<double> fp(size), fm(size);
    double worst = 0.0, scale = 0.0;
    for (size_t c = 0; c < size; ++c) {
        const double h = 1e-7;
        std::vector<double> yp = y, ym = y;
        yp[c] += h, ym[c] -= h;
        view.stateDerivative(t, yp.data(), fp.data());
        view.stateDerivative(t, ym.data(), fm.data());
        const int cb = static_cast<int>(c / 12), cs = static_cast<int>(c % 12);
        for (size_t r = 0; r < size; ++r) {
            const int rb = static_cast<int>(r / 12), rs = static_cast<int>(r % 12);
            double analytic = 0.0;
            if (cb == rb) analytic = J.diag[rb](rs, cs);
            else if (cb == rb - 1) analytic = J.lower[rb](rs, cs);
            else if (cb == rb + 1) analytic = J.upper[rb](rs, cs);
            const double numeric = (fp[r] - fm[r]) / (2 * h);
            worst = std::max(worst, std::abs(analytic - numeric));
            scale = std::max(scale, std::abs(numeric));
        }
    }
    EXPECT_LE(worst, 1e-6 * scale);
}

// The in-plane assembly of the small-angle variants (planarSmallAngleDerivative) against the
// full right-hand side's in-plane rows, with everything that enters it: gravity and a load in
// the plane, SDE and Rayleigh damping, the moving base, every small-angle variant.
TEST(PlanarCoordinates, InPlaneAssemblyIsTheFullRightHandSidesInPlaneRows) {
    // n = 7: the last pair of RFEs (a packet of the assembly) holds a phantom; n = 8: none
    for (int n : {7, 8})
    for (const char* variant : {"nonlinear", "linear", "static-nonlinear", "static-linear"}) {
        Scene s = uniformSpinUp({std::string("model.variant=") + variant, "beam.n=" + std::to_string(n)});
        s.model.gravity = Eigen::Vector3d(9.81, -3.0, 0.0);  // about z0, the spin axis: in the plane
        PointLoad load;
        load.x3 = 5.3;
        load.force = Eigen::Vector3d(1.5, 0.0, -2.0);
        load.moment = Eigen::Vector3d(0.0, 0.7, 0.0);
        s.model.loads = {load};
        s.model.segments[0].retardation = 2e-3;
        s.model.rayleigh.alpha = 0.3, s.model.rayleigh.beta = 1e-4;
        const Model full(s.model);
        ASSERT_EQ(full.rfeCount(), n);
        const Model view = full.planarView(1);
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> u(-0.05, 0.05);
        std::vector<double> y(static_cast<size_t>(view.stateSize()));
        for (double& v : y) v = u(rng);
        if (n == 7)
            for (int s2 = 3; s2 < 6; ++s2) y[12 * 3 + s2] = 0.0, y[12 * 3 + 6 + s2] = 0.0;  // the phantom at rest
        std::vector<double> yFull(static_cast<size_t>(full.stateSize())), fFull(yFull.size()), fView(y.size()), fBack(y.size());
        view.embedPlanar(y.data(), yFull.data());
        for (double t : {0.0, 4.0, 11.0, 20.0}) {
            full.stateDerivative(t, yFull.data(), fFull.data());
            view.stateDerivative(t, y.data(), fView.data());
            view.projectPlanar(fFull.data(), fBack.data());
            double worst = 0.0, scale = 0.0;
            for (size_t k = 0; k < y.size(); ++k)
                worst = std::max(worst, std::abs(fView[k] - fBack[k])), scale = std::max(scale, std::abs(fBack[k]));
            EXPECT_GT(scale, 1.0) << variant;
            EXPECT_LE(worst, 1e-13 * scale) << variant << " at t = " << t << ", n = " << n;
        }
    }
}

bool hasProblemAt(const std::vector<ValidationProblem>& problems, const std::string& key, const std::string& words) {
    for (const ValidationProblem& p : problems)
        if (p.key == key && p.message.find(words) != std::string::npos) return true;
    return false;
}

TEST(PlanarCoordinates, RefusesThePapersLinkNamingTheShearCentreOffset) {
    Scene s = loadScene(test::scenePath("spinup.toml"));
    s.model.coordinates = Coordinates::Planar;
    const std::vector<ValidationProblem> problems = validate(s.model, s.solver, s.time);
    EXPECT_TRUE(hasProblemAt(problems, "beam.segments[1].e", "shear-centre offset")) << describeProblems(problems);
    EXPECT_EQ(problems.size(), 1u) << describeProblems(problems);
    // and the scene file with the override is refused naming file, line and key
    try {
        loadScene(test::scenePath("spinup.toml"), {"model.coordinates=planar"});
        ADD_FAILURE() << "the paper's link was accepted with planar coordinates";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("spinup.toml:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("beam.segments[1].e"), std::string::npos) << e.what();
    }
}

TEST(PlanarCoordinates, RefusesOutOfPlaneLoadsGravityAndSpin) {
    Scene s = uniformSpinUp({"model.coordinates=planar"});
    ASSERT_TRUE(validate(s.model, s.solver, s.time).empty());
    PointLoad load;
    load.x3 = 8.0;
    load.force = Eigen::Vector3d(1.0, 0.0, 0.0);  // in the plane: accepted
    s.model.loads = {load};
    EXPECT_TRUE(validate(s.model, s.solver, s.time).empty());
    s.model.loads[0].force = Eigen::Vector3d(0.0, 0.5, 0.0);  // along the spin axis
    EXPECT_TRUE(hasProblemAt(validate(s.model, s.solver, s.time), "loads[0].force", "out of the plane"));
    s.model.loads[0].force.setZero();
    s.model.loads[0].moment = Eigen::Vector3d(0.0, 0.0, 2.0);  // a twisting moment
    EXPECT_TRUE(hasProblemAt(validate(s.model, s.solver, s.time), "loads[0].moment", "not along the plane's normal"));
    s.model.loads.clear();
    s.model.gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  // along the spin axis z0, axis 2 of {r}
    EXPECT_TRUE(hasProblemAt(validate(s.model, s.solver, s.time), "model.gravity", "out of the plane"));
    s.model.gravity.setZero();
    // the link coned: {r} turned about its axis 1, so the spin axis leaves axes 1 and 2 of {r}
    Eigen::Matrix4d cone = Eigen::Matrix4d::Identity();
    cone.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
    s.model.base.lastToBase = s.model.base.lastToBase * cone;
    EXPECT_TRUE(hasProblemAt(validate(s.model, s.solver, s.time), "base.joints[0]", "rotary joint turns about"));
}

TEST(PlanarCoordinates, ReducedSimulationRefusesAnOutOfPlaneState) {
    const Scene s = uniformSpinUp({"model.coordinates=planar"});
    const Model model(s.model);
    std::vector<double> y(static_cast<size_t>(model.stateSize()), 0.0);
    y[12 * 2 + 1] = 1e-3;  // x2 of RFE 3
    EXPECT_THROW(Simulation(model, s.solver, s.time.outputInterval, 0.0, y), std::invalid_argument);
}

}  // namespace
}  // namespace rfem
