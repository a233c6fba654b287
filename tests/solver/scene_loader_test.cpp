// Scene loader: the shipped scenes give the paper's data, sceneToToml round-trips, --set
// overrides work, and every malformed scene is refused with a message naming key, line and range.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "rfem/scene.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

using test::kPi;

// ---------------------------------------------------------------------------------------------
// Field-by-field equality of two scenes (EXPECT_EQ on doubles: the writer prints 17 digits, so
// a round trip must be exact).

void expectSameSegment(const Segment& a, const Segment& b) {
    EXPECT_EQ(a.length, b.length);
    EXPECT_EQ(a.E, b.E);
    EXPECT_EQ(a.G, b.G);
    EXPECT_EQ(a.rho, b.rho);
    EXPECT_EQ(a.F, b.F);
    EXPECT_EQ(a.J1, b.J1);
    EXPECT_EQ(a.J2, b.J2);
    EXPECT_EQ(a.kappa, b.kappa);
    EXPECT_EQ(a.a1, b.a1);
    EXPECT_EQ(a.a2, b.a2);
    EXPECT_EQ(a.e, b.e);
    EXPECT_EQ(a.retardation, b.retardation);
}

void expectSameProfile(const JointProfile& a, const JointProfile& b) {
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.initial, b.initial);
    EXPECT_EQ(a.final, b.final);
    EXPECT_EQ(a.rate, b.rate);
    EXPECT_EQ(a.start, b.start);
    EXPECT_EQ(a.duration, b.duration);
    EXPECT_EQ(a.times, b.times);
    EXPECT_EQ(a.values, b.values);
    EXPECT_EQ(a.velocities, b.velocities);
    EXPECT_EQ(a.accelerations, b.accelerations);
}

void expectSameScene(const Scene& a, const Scene& b) {
    EXPECT_EQ(a.title, b.title);
    EXPECT_EQ(a.time.end, b.time.end);
    EXPECT_EQ(a.time.outputInterval, b.time.outputInterval);

    const ModelDefinition& ma = a.model;
    const ModelDefinition& mb = b.model;
    EXPECT_EQ(ma.n, mb.n);
    EXPECT_EQ(ma.variant, mb.variant);
    ASSERT_EQ(ma.segments.size(), mb.segments.size());
    for (size_t i = 0; i < ma.segments.size(); ++i) {
        SCOPED_TRACE("segment " + std::to_string(i));
        expectSameSegment(ma.segments[i], mb.segments[i]);
    }
    EXPECT_EQ(ma.gravity, mb.gravity);
    EXPECT_EQ(ma.rayleigh.alpha, mb.rayleigh.alpha);
    EXPECT_EQ(ma.rayleigh.beta, mb.rayleigh.beta);
    ASSERT_EQ(ma.loads.size(), mb.loads.size());
    for (size_t i = 0; i < ma.loads.size(); ++i) {
        SCOPED_TRACE("load " + std::to_string(i));
        EXPECT_EQ(ma.loads[i].x3, mb.loads[i].x3);
        EXPECT_EQ(ma.loads[i].force, mb.loads[i].force);
        EXPECT_EQ(ma.loads[i].moment, mb.loads[i].moment);
    }
    EXPECT_EQ(ma.base.lastToBase, mb.base.lastToBase);
    ASSERT_EQ(ma.base.joints.size(), mb.base.joints.size());
    for (size_t i = 0; i < ma.base.joints.size(); ++i) {
        SCOPED_TRACE("joint " + std::to_string(i));
        const DhJoint& ja = ma.base.joints[i];
        const DhJoint& jb = mb.base.joints[i];
        EXPECT_EQ(ja.type, jb.type);
        EXPECT_EQ(ja.a, jb.a);
        EXPECT_EQ(ja.alpha, jb.alpha);
        EXPECT_EQ(ja.d, jb.d);
        EXPECT_EQ(ja.theta, jb.theta);
        expectSameProfile(ja.profile, jb.profile);
    }

    EXPECT_EQ(a.solver.method, b.solver.method);
    EXPECT_EQ(a.solver.rtol, b.solver.rtol);
    EXPECT_EQ(a.solver.atol, b.solver.atol);
    EXPECT_EQ(a.solver.dt, b.solver.dt);
    EXPECT_EQ(a.solver.jacobian, b.solver.jacobian);
    EXPECT_EQ(a.solver.maxSteps, b.solver.maxSteps);
    EXPECT_EQ(a.solver.maxOrder, b.solver.maxOrder);
    EXPECT_EQ(a.solver.hhtAlpha, b.solver.hhtAlpha);
    EXPECT_EQ(a.solver.fixedStep, b.solver.fixedStep);
    EXPECT_EQ(a.solver.checkStability, b.solver.checkStability);
    EXPECT_EQ(a.solver.modes, b.solver.modes);
    EXPECT_EQ(a.solver.divergenceLimit, b.solver.divergenceLimit);
}

void expectRoundTrip(const Scene& s) {
    const std::string text = sceneToToml(s);
    SCOPED_TRACE(text);
    Scene back;
    ASSERT_NO_THROW(back = parseScene(text, "round-trip.toml")) << text;
    expectSameScene(back, s);
}

// The paper's link (docs/model.md §6), with the example's material written out.
void expectPaperLink(const ModelDefinition& m) {
    ASSERT_EQ(m.segments.size(), 2u);
    const std::vector<Segment> expected = test::paperSegments();
    for (size_t i = 0; i < 2; ++i) {
        SCOPED_TRACE("segment " + std::to_string(i));
        EXPECT_EQ(m.segments[i].E, 6.8950e10);
        EXPECT_EQ(m.segments[i].G, 2.6519e10);
        EXPECT_EQ(m.segments[i].rho, 2766.67);
        expectSameSegment(m.segments[i], expected[i]);
    }
    EXPECT_EQ(m.segments[0].length, 8.0 / 3.0);
    EXPECT_EQ(m.segments[1].length, 16.0 / 3.0);
    EXPECT_EQ(m.n, 6);
    EXPECT_EQ(m.variant, Variant::Nonlinear);
    EXPECT_EQ(m.gravity, Eigen::Vector3d::Zero());
    EXPECT_TRUE(m.loads.empty());
    EXPECT_EQ(m.rayleigh.alpha, 0.0);
    EXPECT_EQ(m.rayleigh.beta, 0.0);
}

// The manipulator of docs/model.md §3: (a, α, d) = (0, 0, 0), (2, π/2, 0), (2, 3π/2, 0), rotary, θ = ψ.
void expectPaperManipulator(const BaseChain& b) {
    ASSERT_EQ(b.joints.size(), 3u);
    const double a[3] = {0.0, 2.0, 2.0}, alpha[3] = {0.0, kPi / 2, 3 * kPi / 2};
    for (size_t i = 0; i < 3; ++i) {
        SCOPED_TRACE("joint " + std::to_string(i));
        EXPECT_EQ(b.joints[i].type, DhJoint::Type::Rotary);
        EXPECT_DOUBLE_EQ(b.joints[i].a, a[i]);
        EXPECT_DOUBLE_EQ(b.joints[i].alpha, alpha[i]);
        EXPECT_EQ(b.joints[i].d, 0.0);
        EXPECT_EQ(b.joints[i].theta, 0.0);
    }
    Eigen::Matrix4d toR;
    toR << 0, 0, 1, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 0, 1;
    EXPECT_EQ(b.lastToBase, toR);
}

// ---------------------------------------------------------------------------------------------
// The shipped scenes.

// deployment.toml is WI: the paper's link, n = 6, nonlinear, cycloidal (π,π,π) → (π/2,π/4,0) in 15 s.
TEST(SceneFiles, DeploymentIsThePapersWI) {
    const Scene s = loadScene(test::scenePath("deployment.toml"));
    expectPaperLink(s.model);
    expectPaperManipulator(s.model.base);
    const double to[3] = {kPi / 2, kPi / 4, 0.0};
    for (size_t i = 0; i < s.model.base.joints.size(); ++i) {
        SCOPED_TRACE("joint " + std::to_string(i));
        const JointProfile& p = s.model.base.joints[i].profile;
        EXPECT_EQ(p.kind, JointProfile::Kind::Cycloidal);
        EXPECT_DOUBLE_EQ(p.initial, kPi);
        EXPECT_DOUBLE_EQ(p.final, to[i]);
        EXPECT_EQ(p.start, 0.0);
        EXPECT_EQ(p.duration, 15.0);
    }
    EXPECT_EQ(s.time.end, 30.0);
    EXPECT_EQ(s.time.outputInterval, 0.01);
    EXPECT_EQ(s.solver.method, Method::Gauss6);
    EXPECT_EQ(s.solver.dt, 0.02);
    EXPECT_EQ(s.solver.rtol, 1e-7);
    EXPECT_EQ(s.solver.atol, 1e-9);
}

// spinup.toml is WII: ψ1 = π/2, ψ3 = 0 held, joint 2 spins up to 6 rad/s in 15 s.
TEST(SceneFiles, SpinupIsThePapersWII) {
    const Scene s = loadScene(test::scenePath("spinup.toml"));
    expectPaperLink(s.model);
    expectPaperManipulator(s.model.base);
    const auto& j = s.model.base.joints;
    ASSERT_EQ(j.size(), 3u);
    EXPECT_EQ(j[0].profile.kind, JointProfile::Kind::Constant);
    EXPECT_DOUBLE_EQ(j[0].profile.initial, kPi / 2);
    EXPECT_EQ(j[1].profile.kind, JointProfile::Kind::SpinUp);
    EXPECT_EQ(j[1].profile.initial, 0.0);
    EXPECT_EQ(j[1].profile.rate, 6.0);
    EXPECT_EQ(j[1].profile.start, 0.0);
    EXPECT_EQ(j[1].profile.duration, 15.0);
    EXPECT_EQ(j[2].profile.kind, JointProfile::Kind::Constant);
    EXPECT_EQ(j[2].profile.initial, 0.0);
    EXPECT_EQ(s.time.end, 30.0);
    EXPECT_EQ(s.time.outputInterval, 0.01);
    EXPECT_EQ(s.solver.method, Method::Gauss6);
    EXPECT_EQ(s.solver.dt, 0.05);
    EXPECT_EQ(s.solver.rtol, 1e-5);
    EXPECT_EQ(s.solver.atol, 1e-7);
}

// uniform_spinup.toml: one uniform isotropic 8 m segment, n = 20, one joint about z0 with WII's profile.
TEST(SceneFiles, UniformSpinupIsKanesUniformBeam) {
    const Scene s = loadScene(test::scenePath("uniform_spinup.toml"));
    ASSERT_EQ(s.model.segments.size(), 1u);
    Segment expected = test::uniformSegment(8.0);
    expected.J2 = expected.J1;  // isotropic
    expectSameSegment(s.model.segments[0], expected);
    EXPECT_EQ(s.model.segments[0].J1, 8.2181e-9);
    EXPECT_EQ(s.model.n, 20);
    EXPECT_EQ(s.model.variant, Variant::Nonlinear);
    EXPECT_EQ(s.time.end, 30.0);
    EXPECT_EQ(s.time.outputInterval, 0.01);
    EXPECT_EQ(s.solver.method, Method::Gauss6);
    EXPECT_EQ(s.solver.dt, 0.02);
    EXPECT_EQ(s.solver.rtol, 1e-7);
    EXPECT_EQ(s.solver.atol, 1e-10);

    ASSERT_EQ(s.model.base.joints.size(), 1u);
    const DhJoint& j = s.model.base.joints[0];
    EXPECT_EQ(j.type, DhJoint::Type::Rotary);
    EXPECT_EQ(j.a, 0.0);
    EXPECT_EQ(j.alpha, 0.0);
    EXPECT_EQ(j.d, 0.0);
    EXPECT_EQ(j.theta, 0.0);
    EXPECT_EQ(j.profile.kind, JointProfile::Kind::SpinUp);
    EXPECT_EQ(j.profile.rate, 6.0);
    EXPECT_EQ(j.profile.duration, 15.0);
    EXPECT_EQ(j.profile.start, 0.0);
    EXPECT_EQ(j.profile.initial, 0.0);

    // to_r: columns r1 = (0,−1,0), r2 = (0,0,−1), r3 = (1,0,0), a proper rotation, no offset.
    const Eigen::Matrix4d& T = s.model.base.lastToBase;
    const Eigen::Vector3d r1 = T.block<3, 1>(0, 0), r2 = T.block<3, 1>(0, 1), r3 = T.block<3, 1>(0, 2);
    EXPECT_EQ(r1, Eigen::Vector3d(0.0, -1.0, 0.0));
    EXPECT_EQ(r2, Eigen::Vector3d(0.0, 0.0, -1.0));
    EXPECT_EQ(r3, Eigen::Vector3d(1.0, 0.0, 0.0));
    EXPECT_EQ(r1.cross(r2), r3);
    EXPECT_EQ((T.topLeftCorner<3, 3>().determinant()), 1.0);
    EXPECT_EQ((T.topRightCorner<3, 1>()), Eigen::Vector3d::Zero());
    EXPECT_EQ(T.row(3), (Eigen::RowVector4d() << 0.0, 0.0, 0.0, 1.0).finished());
}

// In uniform_spinup.toml the beam (axis 3 of {r}) is radial and axis 2 of {r} lies on the spin axis,
// at every angle of the hub: flapwise deflection is U3, in-plane deflection U2.
TEST(SceneFiles, UniformSpinupBeamIsRadialAndAxis2IsTheSpinAxis) {
    const Scene s = loadScene(test::scenePath("uniform_spinup.toml"));
    for (double t : {0.0, 3.0, 15.0, 22.5}) {
        SCOPED_TRACE("t = " + std::to_string(t));
        const BasePose p = evaluateBase(s.model.base, t);
        const Eigen::Matrix3d R = p.A0.topLeftCorner<3, 3>();
        EXPECT_NEAR(R.col(2).z(), 0.0, 1e-15);                        // beam ⟂ spin axis z0
        EXPECT_NEAR(R.col(1).z(), -1.0, 1e-15);          // axis 2 along −z0
        EXPECT_NEAR((p.A0.topRightCorner<3, 1>().norm()), 0.0, 1e-15);   // hub radius 0
    }
}

// ---------------------------------------------------------------------------------------------
// Round trip parseScene(sceneToToml(s)) == s.

// Every shipped scene survives a round trip through sceneToToml.
TEST(SceneRoundTrip, ShippedScenes) {
    for (const char* name : {"deployment.toml", "spinup.toml", "uniform_spinup.toml", "roll_up.toml"}) {
        SCOPED_TRACE(name);
        expectRoundTrip(loadScene(test::scenePath(name)));
    }
}

// A scene using every feature (keyframes, loads, damping, gravity, sliding joint, rk4, ...) round-trips.
TEST(SceneRoundTrip, SceneWithEveryFeature) {
    const std::string text = R"(
title = "every \"feature\" \\ of the format"
[time]
end = 3.0
output_dt = 0.02
[beam]
n = 9
[[beam.segments]]
length = 1.1
E = 7.1e10
G = 2.7e10
rho = 2700.0
F = 1e-4
J1 = 1e-8
J2 = 2e-8
kappa = 3e-8
a1 = 1.2
a2 = 1.3
e = -0.003
retardation = 0.001
[[beam.segments]]
length = 0.7
E = 2.1e11
G = 8.1e10
rho = 7850.0
F = 2e-4
J1 = 3e-8
J2 = 4e-8
kappa = 5e-8
[model]
variant = "linear"
gravity = [0.1, -0.2, -9.81]
[damping]
alpha = 0.05
beta = 1e-4
[[loads]]
x3 = 1.8
force = [1.0, 2.0, 3.0]
moment = [0.0, 0.5, -0.25]
[[loads]]
x3 = 0.3
force = [0.0, 0.0, -7.0]
[solver]
method = "rk4"
dt = 1e-3
rtol = 1e-6
atol = 1e-9
jacobian = "difference"
max_steps = 12345
divergence_limit = 2.5
[base]
to_r = [[0.0, -1.0, 0.0, 0.1], [1.0, 0.0, 0.0, 0.2], [0.0, 0.0, 1.0, 0.3], [0.0, 0.0, 0.0, 1.0]]
[[base.joints]]
type = "rotary"
a = 0.25
alpha = 0.5
d = 0.125
theta = 0.1
[base.joints.profile]
kind = "keyframes"
times = [0.0, 0.5, 1.25, 3.0]
values = [0.0, 0.3, -0.2, 0.1]
velocities = [0.0, 1.0, -1.0, 0.0]
accelerations = [0.0, 0.5, 0.25, 0.0]
[[base.joints]]
type = "sliding"
alpha = 1.5707963267948966
theta = 0.3
[base.joints.profile]
kind = "cycloidal"
from = 0.1
to = 0.6
start = 0.5
duration = 1.5
[[base.joints]]
type = "rotary"
[base.joints.profile]
kind = "spin-up"
initial = 0.2
rate = -2.0
start = 0.25
duration = 2.0
[[base.joints]]
type = "sliding"
[base.joints.profile]
kind = "keyframes"
times = [0.0, 1.0]
values = [0.0, 0.4]
)";
    const Scene s = parseScene(text, "every-feature.toml");
    // The features are really there (a round trip of defaults would prove little).
    ASSERT_EQ(s.model.base.joints.size(), 4u);
    EXPECT_EQ(s.model.base.joints[0].profile.kind, JointProfile::Kind::Keyframes);
    EXPECT_EQ(s.model.base.joints[0].profile.accelerations.size(), 4u);
    EXPECT_EQ(s.model.base.joints[1].type, DhJoint::Type::Sliding);
    EXPECT_EQ(s.model.loads.size(), 2u);
    EXPECT_EQ(s.model.rayleigh.beta, 1e-4);
    EXPECT_EQ(s.model.gravity, (Eigen::Vector3d() << 0.1, -0.2, -9.81).finished());
    EXPECT_EQ(s.model.segments[0].retardation, 0.001);
    EXPECT_EQ(s.title, "every \"feature\" \\ of the format");
    expectRoundTrip(s);
    // The written text is for people too: numbers in their shortest form.
    const std::string written = sceneToToml(s);
    EXPECT_NE(written.find("output_dt = 0.02\n"), std::string::npos) << written;
    EXPECT_NE(written.find("a1 = 1.2\n"), std::string::npos) << written;
}

// A scene built in code, with values that print awkwardly (1/3, 1e-300, −0, integers), round-trips.
TEST(SceneRoundTrip, SceneBuiltInCode) {
    Scene s;
    s.title = "built in code: ünïcödé, tab\there, newline\nthere";
    s.time.end = 1.0 / 3.0;
    s.time.outputInterval = 1.0 / 30.0;
    s.model.n = 0;
    s.model.variant = Variant::Rigid;
    s.model.segments = test::paperSegments();
    s.model.segments[0].e = -0.0;
    s.model.segments[1].retardation = 1e-300;
    s.model.gravity = Eigen::Vector3d(0.0, 0.0, -9.80665);
    s.model.loads.push_back({7.5, Eigen::Vector3d(1e20, -1e-20, 3.0), Eigen::Vector3d(0.0, 2.0, 0.0)});
    s.model.rayleigh = {1.0 / 7.0, 2.0};
    s.solver.method = Method::CvodeBdf;
    s.solver.dt = 1.0 / 300.0;
    s.solver.maxSteps = 42;
    DhJoint j;
    j.type = DhJoint::Type::Sliding;
    j.d = 1.0;
    j.profile.kind = JointProfile::Kind::Constant;
    j.profile.initial = 0.5;
    s.model.base.joints.push_back(j);
    expectRoundTrip(s);
}

// A scene without [solver] whose output_dt is below the default dt still round-trips (dt ≤ output_dt).
TEST(SceneRoundTrip, FineOutputWithoutSolverTable) {
    const Scene s = parseScene(R"(
[time]
end = 0.01
output_dt = 5e-5
[beam]
n = 3
[[beam.segments]]
length = 1.0
E = 7e10
G = 2.6e10
rho = 2700.0
F = 1e-4
J1 = 1e-8
J2 = 1e-8
kappa = 2e-8
)", "fine.toml");
    EXPECT_LE(s.solver.dt, s.time.outputInterval);
    expectRoundTrip(s);
}

// A run shorter than the default output interval (0.01 s) without time.output_dt: the default
// shrinks to the end, so the scene is valid as written back (found by the fuzzer: the default
// 0.01 used to bypass the range (0, end] that an explicit value must obey).
TEST(SceneRoundTrip, ShortRunWithoutOutputInterval) {
    const Scene s = parseScene(R"(
[time]
end = 0.005
[beam]
n = 3
[[beam.segments]]
length = 1.0
E = 7e10
G = 2.6e10
rho = 2700.0
F = 1e-4
J1 = 1e-8
J2 = 1e-8
kappa = 2e-8
)", "short.toml");
    EXPECT_EQ(s.time.outputInterval, 0.005);
    EXPECT_LE(s.solver.dt, s.time.outputInterval);
    expectRoundTrip(s);
}

// ---------------------------------------------------------------------------------------------
// --set overrides.

// beam.n=12, model.variant="linear", solver.rtol=1e-6, beam.segments[1].E=7e10 all take effect.
TEST(SceneOverrides, TakeEffect) {
    const Scene s = loadScene(test::scenePath("deployment.toml"),
                              {"beam.n=12", "model.variant=\"linear\"", "solver.rtol=1e-6", "beam.segments[1].E=7e10"});
    EXPECT_EQ(s.model.n, 12);
    EXPECT_EQ(s.model.variant, Variant::Linear);
    EXPECT_EQ(s.solver.rtol, 1e-6);
    EXPECT_EQ(s.model.segments[1].E, 7e10);
    EXPECT_EQ(s.model.segments[0].E, 6.8950e10);  // the other segment is untouched
    EXPECT_EQ(s.solver.atol, 1e-9);              // and so are the other keys
}

// A string value without quotes (model.variant=linear) is taken as a string.
TEST(SceneOverrides, UnquotedString) {
    const Scene s = loadScene(test::scenePath("spinup.toml"), {"model.variant=linear"});
    EXPECT_EQ(s.model.variant, Variant::Linear);
}

// Overrides may add keys and tables the file lacks, and an integer is accepted for a float key.
TEST(SceneOverrides, AddKeysAndTables) {
    const Scene s = loadScene(test::scenePath("spinup.toml"),
                              {"time.end=2", "damping.beta=1e-4", "model.gravity=[0, 0, -9.81]", "solver.method=rk4",
                               "solver.dt=1e-4"});
    EXPECT_EQ(s.time.end, 2.0);
    EXPECT_EQ(s.model.rayleigh.beta, 1e-4);
    EXPECT_EQ(s.model.gravity, (Eigen::Vector3d() << 0.0, 0.0, -9.81).finished());
    EXPECT_EQ(s.solver.method, Method::Rk4);
}

// Blanks around the key of an override are ignored.
TEST(SceneOverrides, BlanksAroundTheKey) {
    const Scene s = loadScene(test::scenePath("spinup.toml"), {" beam.n = 12"});
    EXPECT_EQ(s.model.n, 12);
}

// Later overrides of the same key win.
TEST(SceneOverrides, LastOneWins) {
    const Scene s = loadScene(test::scenePath("spinup.toml"), {"beam.n=12", "beam.n=9"});
    EXPECT_EQ(s.model.n, 9);
}

// A missing scene file is a SceneError naming the file.
TEST(SceneErrors, MissingFile) {
    try {
        loadScene("/nonexistent/dir/scene.toml");
        FAIL() << "no exception";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/scene.toml"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos)
            << "the system's reason: " << e.what();
    }
}

// A directory given as the scene is refused as such (not as a scene missing its tables).
TEST(SceneErrors, DirectoryIsNotAScene) {
    try {
        loadScene(RFEM_SCENES_DIR);
        FAIL() << "no exception";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
    }
}

// ---------------------------------------------------------------------------------------------
// Malformed scenes, table-driven.

// A valid scene exercising every table; the cases below break one thing each.
const char* const kBase = R"(title = "base scene"

[time]
end = 2.0
output_dt = 0.01

[beam]
n = 6

[[beam.segments]]
length = 1.0
E = 7.0e10
G = 2.6e10
rho = 2700.0
F = 1.0e-4
J1 = 1.0e-8
J2 = 2.0e-8
kappa = 3.0e-8
a1 = 1.2
a2 = 1.3
e = 0.0

[[beam.segments]]
length = 2.0
E = 7.1e10
G = 2.7e10
rho = 2800.0
F = 1.1e-4
J1 = 1.1e-8
J2 = 2.1e-8
kappa = 3.1e-8

[model]
variant = "nonlinear"
gravity = [0.0, 0.0, -9.81]

[damping]
alpha = 0.0
beta = 1.0e-4

[[loads]]
x3 = 3.0
force = [1.0, 0.0, 0.0]

[solver]
method = "cvode-bdf"
rtol = 1.0e-8
atol = 1.0e-10

[base]
to_r = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]

[[base.joints]]
type = "rotary"
a = 0.5
[base.joints.profile]
kind = "keyframes"
times = [0.0, 1.0, 2.0]
values = [0.0, 1.0, 0.5]

[[base.joints]]
type = "sliding"
alpha = 1.5707963267948966
[base.joints.profile]
kind = "cycloidal"
from = 0.0
to = 0.3
duration = 1.0
)";

struct BadCase {
    const char* name;
    std::string find;                    // text of kBase to replace (first occurrence)
    std::string replace;                 // its replacement
    std::vector<std::string> overrides;  // --set assignments
    std::string key;                     // key path the message must name ("" for syntax errors)
    std::string lineOf;                  // the message must give the line of this text in the
                                         // modified scene; "" for an override ("--set" instead)
    std::string fragment;                // part of the description of what is valid
};

std::string replaced(const BadCase& c) {
    std::string text = kBase;
    if (c.find.empty()) return text;
    const size_t at = text.find(c.find);
    if (at == std::string::npos) ADD_FAILURE() << c.name << ": '" << c.find << "' not in the base scene";
    else text.replace(at, c.find.size(), c.replace);
    return text;
}

int lineOf(const std::string& text, const std::string& what) {
    const size_t at = text.find(what);
    if (at == std::string::npos) return -1;
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

const std::vector<BadCase>& badCases() {
    static const std::vector<BadCase> cases = {
        // unknown keys, with a suggestion
        {"unknown segment key", "length = 1.0", "lenght = 1.0", {}, "beam.segments[0].lenght", "lenght",
         "did you mean 'length'?"},
        {"unknown table", "[solver]", "[solvr]", {}, "solvr", "[solvr]", "did you mean 'solver'?"},
        {"unknown profile key", "duration = 1.0", "duraton = 1.0", {}, "base.joints[1].profile.duraton", "duraton",
         "did you mean 'duration'?"},
        // wrong types
        {"string for a number", "E = 7.0e10", "E = \"7.0e10\"", {}, "beam.segments[0].E", "E = \"7", "> 0 Pa"},
        {"float for an integer", "n = 6", "n = 6.5", {}, "beam.n", "n = 6.5", "an integer in [0, 1000000]"},
        {"number for a string", "variant = \"nonlinear\"", "variant = 3", {}, "model.variant", "variant = 3",
         "\"nonlinear\""},
        {"number for a table", "[time]\nend = 2.0\noutput_dt = 0.01\n", "time = 5\n", {}, "time", "time = 5",
         "must be a table"},
        {"table for an array of tables", "[[loads]]", "[loads]", {}, "loads", "[loads]", "array of tables"},
        {"two gravity components", "gravity = [0.0, 0.0, -9.81]", "gravity = [0.0, -9.81]", {}, "model.gravity",
         "gravity = [0.0, -9.81]", "an array of 3 numbers"},
        // missing required keys: the line of the table that lacks them
        {"missing rho", "rho = 2700.0\n", "", {}, "beam.segments[0].rho", "[[beam.segments]]",
         "missing required key; expected a finite number > 0 kg/m^3"},
        {"missing [time]", "[time]\nend = 2.0\noutput_dt = 0.01\n", "", {}, "time", "title", "missing required table"},
        {"title not a string", "title = \"base scene\"", "title = 3", {}, "title", "title = 3", "must be a string"},
        {"missing time.end", "end = 2.0\n", "", {}, "time.end", "[time]", "> 0 s"},
        {"missing beam.n", "n = 6\n", "", {}, "beam.n", "[beam]", "an integer in [0, 1000000]"},
        {"missing cycloidal to", "to = 0.3\n", "", {}, "base.joints[1].profile.to", "[base.joints.profile]\nkind = \"cyc",
         "missing required key"},
        // non-finite numbers
        {"E = inf", "E = 7.0e10", "E = inf", {}, "beam.segments[0].E", "E = inf", "a finite number > 0 Pa"},
        {"G = nan", "G = 2.7e10", "G = nan", {}, "beam.segments[1].G", "G = nan", "a finite number > 0 Pa"},
        {"gravity -inf", "gravity = [0.0, 0.0, -9.81]", "gravity = [0.0, 0.0, -inf]", {}, "model.gravity[2]",
         "gravity = ", "a finite number"},
        // non-positive material and section data
        {"E = 0", "E = 7.1e10", "E = 0.0", {}, "beam.segments[1].E", "E = 0.0", "> 0 Pa"},
        {"G < 0", "G = 2.6e10", "G = -2.6e10", {}, "beam.segments[0].G", "G = -2.6e10", "> 0 Pa"},
        {"rho = 0", "rho = 2800.0", "rho = 0.0", {}, "beam.segments[1].rho", "rho = 0.0", "> 0 kg/m^3"},
        {"F < 0", "F = 1.0e-4", "F = -1.0e-4", {}, "beam.segments[0].F", "F = -1.0e-4", "> 0 m^2"},
        {"J1 = 0", "J1 = 1.1e-8", "J1 = 0.0", {}, "beam.segments[1].J1", "J1 = 0.0", "> 0 m^4"},
        {"J2 < 0", "J2 = 2.0e-8", "J2 = -2.0e-8", {}, "beam.segments[0].J2", "J2 = -2.0e-8", "> 0 m^4"},
        {"kappa = 0", "kappa = 3.0e-8", "kappa = 0", {}, "beam.segments[0].kappa", "kappa = 0", "> 0 m^4"},
        {"length = 0", "length = 2.0", "length = 0.0", {}, "beam.segments[1].length", "length = 0.0", "> 0 m"},
        {"length < 0", "length = 1.0", "length = -1.0", {}, "beam.segments[0].length", "length = -1.0", "> 0 m"},
        // division
        {"n < 0", "n = 6", "n = -1", {}, "beam.n", "n = -1", "an integer in [0, 1000000]"},
        {"n too large", "n = 6", "n = 1000001", {}, "beam.n", "n = 1000001", "an integer in [0, 1000000]"},
        {"n far too large", "n = 6", "n = 9223372036854775807", {}, "beam.n", "n = 9223", "[0, 1000000]"},
        {"a1 < 1", "a1 = 1.2", "a1 = 0.9", {}, "beam.segments[0].a1", "a1 = 0.9", "≥ 1"},
        // time grid
        {"output_dt = 0", "output_dt = 0.01", "output_dt = 0.0", {}, "time.output_dt", "output_dt = 0.0", "(0, 2] s"},
        {"output_dt < 0", "output_dt = 0.01", "output_dt = -0.01", {}, "time.output_dt", "output_dt = -0.01",
         "(0, 2] s"},
        {"output_dt > end", "output_dt = 0.01", "output_dt = 2.5", {}, "time.output_dt", "output_dt = 2.5", "(0, 2] s"},
        {"end = 0", "end = 2.0", "end = 0.0", {}, "time.end", "end = 0.0", "> 0 s"},
        // solver
        {"rtol = 1", "rtol = 1.0e-8", "rtol = 1.0", {}, "solver.rtol", "rtol = 1.0", "(0, 1)"},
        {"rtol = 0", "rtol = 1.0e-8", "rtol = 0.0", {}, "solver.rtol", "rtol = 0.0", "(0, 1)"},
        {"atol < 0", "atol = 1.0e-10", "atol = -1.0e-10", {}, "solver.atol", "atol = -1.0e-10", "(0, 1)"},
        {"atol > 1", "atol = 1.0e-10", "atol = 2.0", {}, "solver.atol", "atol = 2.0", "(0, 1)"},
        {"huge integer rtol", "rtol = 1.0e-8", "rtol = 9223372036854775807", {}, "solver.rtol", "rtol = 9223",
         "(0, 1)"},
        {"unknown method", "method = \"cvode-bdf\"", "method = \"rk45\"", {}, "solver.method", "method = \"rk45\"",
         "\"rk4\", \"dopri5\""},
        {"dt > output_dt", "method = \"cvode-bdf\"", "method = \"newmark\"\ndt = 0.02", {}, "solver.dt", "dt = 0.02",
         "≤ time.output_dt: newmark steps at most one output interval"},
        {"unknown jacobian", "atol = 1.0e-10", "atol = 1.0e-10\njacobian = \"numeric\"", {}, "solver.jacobian",
         "jacobian = ", "\"analytic\", \"difference\""},
        // model
        {"unknown variant", "variant = \"nonlinear\"", "variant = \"nonlinaer\"", {}, "model.variant", "variant = ",
         "did you mean \"nonlinear\"?"},
        {"negative damping", "beta = 1.0e-4", "beta = -1.0e-4", {}, "damping.beta", "beta = -1.0e-4", "≥ 0 s"},
        // keyframes
        {"keyframe times not increasing", "times = [0.0, 1.0, 2.0]", "times = [0.0, 2.0, 1.0]", {},
         "base.joints[0].profile.times", "times = [0.0, 2.0", "increase strictly"},
        {"keyframe values too few", "values = [0.0, 1.0, 0.5]", "values = [0.0, 1.0]", {},
         "base.joints[0].profile.values", "values = [0.0, 1.0]", "as many values as times"},
        {"single keyframe", "times = [0.0, 1.0, 2.0]\nvalues = [0.0, 1.0, 0.5]", "times = [0.0]\nvalues = [0.0]", {},
         "base.joints[0].profile.times", "times = [0.0]", "at least 2 knots"},
        {"keyframe time < 0", "times = [0.0, 1.0, 2.0]", "times = [-1.0, 1.0, 2.0]", {},
         "base.joints[0].profile.times[0]", "times = [-1.0", "≥ 0 s"},
        {"keyframe velocities count", "values = [0.0, 1.0, 0.5]", "values = [0.0, 1.0, 0.5]\nvelocities = [0.0]", {},
         "base.joints[0].profile.velocities", "velocities = ", "one per knot"},
        {"keyframe times missing", "times = [0.0, 1.0, 2.0]\n", "", {}, "base.joints[0].profile.times",
         "[base.joints.profile]", "missing required key"},
        {"unknown profile kind", "kind = \"cycloidal\"", "kind = \"cycloid\"", {}, "base.joints[1].profile.kind",
         "kind = \"cycloid\"", "\"spin-up\""},
        {"zero duration", "duration = 1.0", "duration = 0.0", {}, "base.joints[1].profile.duration",
         "duration = 0.0", "> 0 s"},
        {"unknown joint type", "type = \"sliding\"", "type = \"prismatic\"", {}, "base.joints[1].type",
         "type = \"prismatic\"", "\"rotary\", \"sliding\""},
        // to_r
        {"to_r scaled", "to_r = [[1.0,", "to_r = [[2.0,", {}, "base.to_r", "to_r", "rotation (orthonormal, det +1)"},
        {"to_r reflection", "[0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]", "[0.0, 0.0, -1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]",
         {}, "base.to_r", "to_r", "det +1"},
        {"to_r last row", "[0.0, 0.0, 0.0, 1.0]]", "[0.0, 0.0, 1.0, 1.0]]", {}, "base.to_r", "to_r",
         "last row [0, 0, 0, 1]"},
        {"to_r 3 rows", ", [0.0, 0.0, 0.0, 1.0]]", "]", {}, "base.to_r", "to_r", "4 rows of 4 numbers"},
        {"to_r text entry", "to_r = [[1.0,", "to_r = [[\"one\",", {}, "base.to_r", "to_r", "4 rows of 4 numbers"},
        // loads
        {"load beyond the tip", "x3 = 3.0", "x3 = 3.5", {}, "loads[0].x3", "x3 = 3.5", "[0, 3] m"},
        {"load before the clamp", "x3 = 3.0", "x3 = -0.5", {}, "loads[0].x3", "x3 = -0.5", "[0, 3] m"},
        {"load force nan", "force = [1.0, 0.0, 0.0]", "force = [1.0, nan, 0.0]", {}, "loads[0].force[1]",
         "force = ", "a finite number"},
        // TOML syntax errors (no key to name: the line and what the parser expected)
        {"syntax: garbage after a value", "E = 7.0e10", "E = 7.0e10 x", {}, "beam.segments[0].E", "E = 7.0e10 x",
         "TOML syntax error"},
        {"syntax: unterminated string", "title = \"base scene\"", "title = \"base scene", {}, "title", "title",
         "TOML syntax error"},
        {"syntax: duplicate key", "a2 = 1.3", "a2 = 1.3\na2 = 1.4", {}, "beam.segments[0].a2", "a2 = 1.4",
         "TOML syntax error"},
        {"syntax: bad number in a nested table", "to = 0.3", "to = 0.3.1", {}, "base.joints[1].profile.to",
         "to = 0.3.1", "TOML syntax error"},
        {"syntax: bad table header", "[damping]", "[damping", {}, "damping", "[damping", "TOML syntax error"},
        // toml++ 3.3 trips over these (a failed assertion; an "unreachable" switch default for
        // non-ASCII characters outside strings), as the fuzzer found: they are syntax errors
        // (assertions off; the non-ASCII characters shielded, toml_shield.hpp)
        {"syntax: [[[ header", "[[loads]]", "[[[loads]]]", {}, "", "[[[loads]]]", "TOML syntax error"},
        {"syntax: non-ASCII key", "alpha = 0.0", "\u03b1 = 0.0", {}, "", "\u03b1 = 0.0", "TOML syntax error"},
        {"syntax: non-ASCII after a value", "alpha = 0.0", "alpha = 0.0\u00e9", {}, "damping.alpha",
         "alpha = 0.0\u00e9", "TOML syntax error"},
        // --set
        {"--set without =", "", "", {"beam.n"}, "beam.n", "", "key=value"},
        {"--set without key", "", "", {"=12"}, "=12", "", "key=value"},
        {"--set empty path", "", "", {".=3"}, ".", "", "key path"},
        {"--set unknown key", "", "", {"beam.nn=12"}, "beam.nn", "", "did you mean 'n'?"},
        {"--set bad value", "", "", {"beam.segments[1].E=-5"}, "beam.segments[1].E", "", "> 0 Pa"},
        {"--set wrong type", "", "", {"beam.n=twelve"}, "beam.n", "", "an integer in [0, 1000000]"},
        {"--set bad variant", "", "", {"model.variant=linaer"}, "model.variant", "", "did you mean \"linear\"?"},
        {"--set no such element", "", "", {"beam.segments[5].E=7e10"}, "beam.segments[5].E", "", "indices 0 to 1"},
        {"--set index of a table", "", "", {"time[0].end=1"}, "time[0].end", "", "not an array"},
        {"--set non-numeric index", "", "", {"beam.segments[x].E=7e10"}, "beam.segments[x].E", "", "index"},
        {"--set unclosed bracket", "", "", {"beam.segments[1.E=7e10"}, "beam.segments[1.E", "", "index"},
        {"--set into a value", "", "", {"beam.n.x=1"}, "beam.n.x", "", "not a table"},
        {"--set empty segments", "", "", {"beam.segments=[]"}, "beam.segments", "", "non-empty array of tables"},
        {"--set in a missing array", "", "", {"links[0].x=1"}, "links[0].x", "", "'links' is not in the scene"},
        {"--set in a misspelt array", "", "", {"beam.segment[0].E=1e11"}, "beam.segment[0].E", "",
         "'beam.segment' is not in the scene; did you mean 'beam.segments'?"},
        {"--set a whole element", "", "", {"beam.segments[0]=1"}, "beam.segments[0]", "", "key of a table"},
        {"--set element entry nan", "", "", {"model.gravity=[0, 0, nan]"}, "model.gravity[2]", "", "a finite number"},
        {"--set profile missing key", "", "", {"base.joints[1].profile={kind = \"spin-up\", duration = 1.0}"},
         "base.joints[1].profile.rate", "", "missing required key"},
    };
    return cases;
}

class BadScene : public ::testing::TestWithParam<size_t> {};

// Each malformed scene throws SceneError naming the key path, the line (or "--set") and the valid range.
TEST_P(BadScene, IsRefusedWithAGoodMessage) {
    const BadCase& c = badCases()[GetParam()];
    SCOPED_TRACE(c.name);
    const std::string text = replaced(c);
    try {
        parseScene(text, "bad.toml", c.overrides);
        FAIL() << c.name << ": accepted";
    } catch (const SceneError& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.file().rfind("bad.toml", 0), 0u) << what;
        EXPECT_NE(what.find("bad.toml"), std::string::npos) << what;
        if (!c.key.empty()) {
            EXPECT_EQ(e.key(), c.key) << what;
            EXPECT_NE(what.find(c.key), std::string::npos) << what;
        }
        if (c.lineOf.empty()) {
            EXPECT_EQ(e.line(), 0) << what;
            EXPECT_NE(what.find("--set"), std::string::npos) << what;
        } else {
            const int line = lineOf(text, c.lineOf);
            ASSERT_GT(line, 0) << "'" << c.lineOf << "' not in the scene";
            EXPECT_EQ(e.line(), line) << what;
            EXPECT_NE(what.find("bad.toml:" + std::to_string(line) + ":"), std::string::npos) << what;
        }
        EXPECT_NE(what.find(c.fragment), std::string::npos) << what;
    } catch (const std::exception& e) {
        FAIL() << c.name << ": not a SceneError: " << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(Table, BadScene, ::testing::Range<size_t>(0, badCases().size()),
                         [](const ::testing::TestParamInfo<size_t>& param) {
                             std::string name = badCases()[param.param].name;
                             for (char& ch : name)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return std::to_string(param.param) + "_" + name;
                         });

// The base scene of the table is itself valid (so each case fails for its one change only).
TEST(SceneErrors, BaseSceneIsValid) {
    const Scene s = parseScene(kBase, "base.toml");
    EXPECT_EQ(s.model.segments.size(), 2u);
    EXPECT_EQ(s.model.base.joints.size(), 2u);
    EXPECT_EQ(s.model.loads.size(), 1u);
}

// Empty lists remove the loads and the joints (a fixed base).
TEST(SceneOverrides, EmptyListsRemoveLoadsAndJoints) {
    const Scene s = parseScene(kBase, "base.toml", {"loads=[]", "base.joints=[]"});
    EXPECT_TRUE(s.model.loads.empty());
    EXPECT_TRUE(s.model.base.joints.empty());
    expectRoundTrip(s);
}

// The table holds at least 25 cases.
TEST(SceneErrors, TableIsLarge) { EXPECT_GE(badCases().size(), 25u); }

// Errors in a scene file loaded from disk name the file path and the line.
TEST(SceneErrors, FileErrorsNameThePath) {
    try {
        loadScene(test::scenePath("spinup.toml"), {"solver.rtol=2"});
        FAIL() << "accepted";
    } catch (const SceneError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("spinup.toml"), std::string::npos) << what;
        EXPECT_NE(what.find("--set solver.rtol"), std::string::npos) << what;
        EXPECT_NE(what.find("(0, 1)"), std::string::npos) << what;
    }
}

}  // namespace
}  // namespace rfem
