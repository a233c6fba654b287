// The engine of `rfem sweep` (studies/sweep_*): its specs, the [*] key of --set, the metrics
// (the residual vibration of a free cantilever released from a known deflection against the
// analytic amplitude) and resuming a sweep stopped after k points.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rfem/analysis.hpp"
#include "rfem/studies/sweep_local.hpp"
#include "rfem/studies/sweep_plan.hpp"
#include "rfem/studies/sweep_study.hpp"
#include "test_support.hpp"

namespace {

using namespace rfem;
using namespace rfem::studies;
namespace fs = std::filesystem;

std::string errorOf(const std::vector<std::string>& varies, bool zip = false) {
    try {
        (void)makeSweepPlan(varies, zip);
    } catch (const SweepSpecError& e) {
        return e.what();
    }
    return "";
}

TEST(SweepPlan, RangesListsAndLogRanges) {
    const SweepAxis r = parseSweepAxis("base.joints[*].profile.duration=2:30:57");
    ASSERT_EQ(r.values.size(), 57u);
    EXPECT_EQ(r.values[0], "2");
    EXPECT_EQ(r.values[1], "2.5");
    EXPECT_EQ(r.values[16], "10");  // whole numbers without a point or an exponent
    EXPECT_EQ(r.values[56], "30");
    for (size_t k = 0; k < 57; ++k) EXPECT_EQ(std::stod(r.values[k]), 2.0 + 0.5 * static_cast<double>(k));
    const SweepAxis l = parseSweepAxis("solver.rtol=log:1e-8:1e-4:5");
    ASSERT_EQ(l.values.size(), 5u);
    EXPECT_TRUE(l.logarithmic);
    for (size_t k = 0; k < 5; ++k) EXPECT_NEAR(std::log10(l.numbers[k]), -8.0 + static_cast<double>(k), 1e-12);
    EXPECT_EQ(l.values.front(), "1e-08");
    EXPECT_EQ(l.values.back(), "0.0001");
    const SweepAxis w = parseSweepAxis("model.variant=[linear, \"nonlinear\", exact]");
    EXPECT_EQ(w.values, (std::vector<std::string>{"linear", "\"nonlinear\"", "exact"}));
    EXPECT_TRUE(std::isnan(w.numbers[0]));
    // every value's shortest text reads back to the double it stands for
    const SweepAxis odd = parseSweepAxis("beam.segments[0].E=0.1:0.7:7");
    for (size_t k = 0; k < 7; ++k) EXPECT_EQ(std::stod(odd.values[k]), odd.numbers[k]);
    EXPECT_EQ(odd.values[2], "0.3");  // rounded to 15 digits, not 0.30000000000000004
    EXPECT_EQ(parseSweepAxis("x=log:0.5:8:5").values, (std::vector<std::string>{"0.5", "1", "2", "4", "8"}));
}

TEST(SweepPlan, ProductVariesTheLastKeyFastestAndZipPairs) {
    const SweepPlan p = makeSweepPlan({"a=[1,2]", "b=[x,y,z]"}, false);
    ASSERT_EQ(p.size(), 6u);
    EXPECT_EQ(p.values(0), (std::vector<std::string>{"1", "x"}));
    EXPECT_EQ(p.values(1), (std::vector<std::string>{"1", "y"}));
    EXPECT_EQ(p.values(5), (std::vector<std::string>{"2", "z"}));
    EXPECT_EQ(p.overrides(4), (std::vector<std::string>{"a=2", "b=y"}));
    const SweepPlan z = makeSweepPlan({"a=[1,2,3]", "b=[x,y,z]"}, true);
    ASSERT_EQ(z.size(), 3u);
    EXPECT_EQ(z.values(2), (std::vector<std::string>{"3", "z"}));
}

TEST(SweepPlan, BadSpecsNameTheirVary) {
    for (const std::string bad : {"beam.n=6:12:0", "beam.n=[]", "beam.n=6:12", "beam.n=a:12:3", "beam.n=6:12:2.5",
                                   "beam.n", "=[1]", "beam.n=log:0:1:3", "beam.n=[1,,2]", "beam.n=6:7:1"}) {
        const std::string e = errorOf({bad});
        EXPECT_EQ(e.rfind("--vary " + bad + ":", 0), 0u) << bad << " -> " << e;
    }
    EXPECT_NE(errorOf({"beam.n=6:12:0"}).find("empty range"), std::string::npos);
    EXPECT_NE(errorOf({"a=[1,2]", "b=[1]"}, true).find("--zip"), std::string::npos);
    EXPECT_NE(errorOf({"a=[1,2]", "a=[3]"}).find("varied twice"), std::string::npos);
    EXPECT_NE(errorOf({}).find("--vary"), std::string::npos);
}

TEST(SweepPlan, ValuesTheSceneRefusesNameTheirVary) {
    const Scene scene = loadScene(test::scenePath("spinup.toml"));
    const auto check = [&](const std::string& vary) -> std::string {
        try {
            checkSweepAxes(scene, "spinup.toml", makeSweepPlan({vary}, false));
        } catch (const SweepSpecError& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_EQ(check("beam.n=[3,6]"), "");
    EXPECT_EQ(check("base.joints[1].profile.duration=2:30:57"), "");
    // joints 1 and 3 of the spin-up hold still: a constant profile has no duration
    const std::string star = check("base.joints[*].profile.duration=2:30:57");
    EXPECT_NE(star.find("base.joints[0].profile.duration: value = 2: unknown key"), std::string::npos) << star;
    const std::string unknown = check("beam.nn=[3,6]");
    EXPECT_EQ(unknown.rfind("--vary beam.nn=[3,6]: value 3:", 0), 0u) << unknown;
    EXPECT_NE(unknown.find("beam.nn"), std::string::npos) << unknown;
    const std::string type = check("beam.n=[6, six]");
    EXPECT_EQ(type.rfind("--vary beam.n=[6, six]: value six:", 0), 0u) << type;
    const std::string range = check("solver.dt=-1:1:3");  // the range's end is out of range
    EXPECT_EQ(range.rfind("--vary solver.dt=-1:1:3: value -1:", 0), 0u) << range;
    const std::string notArray = check("beam.n[*].x=[1]");
    EXPECT_NE(notArray.find("not an array"), std::string::npos) << notArray;
}

TEST(SweepPlan, StarSetsTheKeyInEveryElement) {
    const Scene s = loadScene(test::scenePath("deployment.toml"), {"base.joints[*].profile.duration=7.5"});
    ASSERT_EQ(s.model.base.joints.size(), 3u);
    for (const DhJoint& j : s.model.base.joints) EXPECT_EQ(j.profile.duration, 7.5);
    EXPECT_EQ(restTime(s), 7.5);
    try {
        (void)loadScene(test::scenePath("deployment.toml"), {"base.joints[*].profile.duration=-1"});
        ADD_FAILURE() << "a negative duration was taken";
    } catch (const SceneError& e) {
        EXPECT_EQ(e.key(), "base.joints[0].profile.duration");  // the element, as if written out
    }
}

// Samples of A cos(ωt) + c after a maneuver that ends at t_rest, with large motion before it.
TEST(SweepMetrics, ResidualIsHalfThePeakToPeakAfterTheRestTime) {
    const double A = 0.02, c = 0.3, omega = 5.0, rest = 2.0;
    SweepMetricsAccumulator acc(rest);
    for (int k = 0; k <= 1000; ++k) {
        Sample s;
        s.t = 0.01 * k;
        const double v = s.t < rest ? 5.0 * std::sin(s.t) : c + A * std::cos(omega * (s.t - rest));
        s.tip.U2 = v, s.tip.U3 = -v, s.tip.theta = 0.1 * v, s.tip.U = 0.0;
        s.energy.kinetic = s.t, s.energy.elastic = 2 * s.t;
        acc.add(s);
    }
    const SweepMetrics m = acc.result();
    // after rest: 5.2 s at ω = 5: the samples pass both extremes within (ω·0.01)²/2
    EXPECT_NEAR(m.residual[0], A, A * 2e-3);
    EXPECT_NEAR(m.residual[1], A, A * 2e-3);
    EXPECT_NEAR(m.residual[2], 0.1 * A, 0.1 * A * 2e-3);
    EXPECT_EQ(m.residual[3], 0.0);
    EXPECT_NEAR(m.peak[0], 5.0 * std::sin(1.57), 1e-12);  // the largest sample before the rest time
    EXPECT_NEAR(m.peakTime[0], 1.57, 1e-12);
    EXPECT_EQ(m.kineticEnd, 10.0);
    EXPECT_EQ(m.elasticEnd, 20.0);
    EXPECT_TRUE(std::isnan(SweepMetricsAccumulator(11.0).result().residual[0]));  // nothing after rest
}

// A free cantilever (fixed base: at rest from t = 0) released from its first bending mode with
// tip deflection A vibrates as A cos(ω1 t) in the linear model: its residual is A.
TEST(SweepMetrics, FreeCantileverReleasedFromAKnownDeflection) {
    Segment seg = test::uniformSegment(2.0);
    std::ostringstream text;
    const int n = 8;
    ModelDefinition def;
    def.n = n;
    def.segments = {seg};
    def.variant = Variant::Linear;
    const Model model(def);
    const NaturalModes modes = naturalModes(model, 4);
    // the first mode whose tip moves along U2
    int mode = -1;
    TipDisplacement tip;
    for (int k = 0; k < 4 && mode < 0; ++k) {
        const Eigen::VectorXd shape = modes.shapes.col(k);
        tip = model.tipDisplacement(shape.data());
        if (std::abs(tip.U2) > 100 * std::abs(tip.U3)) mode = k;
    }
    ASSERT_GE(mode, 0);
    const double A = 0.01, omega = modes.omega(mode), period = 2 * M_PI / omega;
    std::vector<double> y0(static_cast<size_t>(12 * n), 0.0);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 6; ++j) y0[static_cast<size_t>(12 * i + j)] = A / tip.U2 * modes.shapes(6 * i + j, mode);
    Scene scene;
    scene.model = def;
    scene.solver.method = Method::Gauss6;
    scene.solver.dt = period / 100;
    scene.solver.rtol = 1e-12, scene.solver.atol = 1e-14;
    scene.time.end = 5 * period;
    scene.time.outputInterval = period / 100;  // samples at the extremes t = kT/2
    const SweepPointResult r = runSweepPoint(sceneToToml(scene), "cantilever", {}, nullptr, y0);
    ASSERT_EQ(r.status, "ok") << r.message;
    EXPECT_EQ(r.metrics.restTime, 0.0);
    EXPECT_NEAR(r.metrics.residual[0], A, 1e-6 * A);
    EXPECT_NEAR(r.metrics.peak[0], A, 1e-6 * A);
    EXPECT_LT(r.metrics.residual[1], 1e-6 * A);  // nothing in the other plane
}

std::string withoutColumn(const std::string& text, const std::string& column) {
    const CsvTable t = parseCsvTable(text);
    const int c = t.column(column);
    std::string out;
    for (const std::string& comment : t.comments) out += comment + "\n";
    for (const auto& row : t.rows) {
        for (size_t k = 0; k < row.size(); ++k)
            if (static_cast<int>(k) != c) out += csvField(row[k]) + ",";
        out += "\n";
    }
    return out;
}

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Stopped after k points (as if killed), the rerun runs only the others and writes the same
// CSV as an uninterrupted sweep (but for the CPU times, a measurement).
TEST(SweepResume, StoppedAfterKPointsTheRerunRunsOnlyTheRest) {
    std::string templ = (fs::temp_directory_path() / "rfem-sweep-test-XXXXXX").string();
    ASSERT_NE(::mkdtemp(templ.data()), nullptr);
    const fs::path dir = templ;
    const Scene scene = loadScene(test::scenePath("spinup.toml"), {"time.end=2", "time.output_dt=0.05"});
    const SweepPlan plan = makeSweepPlan({"base.joints[1].profile.rate=[2,4]", "base.joints[1].profile.duration=1:1.5:3"}, false);
    const SweepStudy study(scene, "spinup.toml", plan, sweepMetricNames());
    SweepRunOptions options;
    SweepStore whole(study, (dir / "whole.csv").string());
    EXPECT_EQ(runSweepLocal(study, whole, options), 6u);

    const std::string path = (dir / "resumed.csv").string();
    {
        SweepStore first(study, path);
        options.stopAfter = 2;
        EXPECT_EQ(runSweepLocal(study, first, options), 2u);
    }
    EXPECT_EQ(parseCsvTable(readFile(path)).rows.size(), 2u);
    SweepStore second(study, path);
    std::string note;
    EXPECT_EQ(second.resume(note), 2u);
    EXPECT_EQ(note, "");
    options.stopAfter = 0;
    EXPECT_EQ(runSweepLocal(study, second, options), 4u);  // no point run twice
    EXPECT_EQ(withoutColumn(readFile(path), "cpu_s"), withoutColumn(readFile(dir / "whole.csv"), "cpu_s"));
    EXPECT_EQ(parseCsvTable(readFile(path)).rows.size(), 6u);

    // the rows of another scene are not taken
    const SweepStudy other(loadScene(test::scenePath("spinup.toml"), {"time.end=3"}), "spinup.toml", plan, sweepMetricNames());
    SweepStore third(other, path);
    EXPECT_EQ(third.resume(note), 0u);
    EXPECT_NE(note.find("another scene"), std::string::npos) << note;
    fs::remove_all(dir);
}

}  // namespace
