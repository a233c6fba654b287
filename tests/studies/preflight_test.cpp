// The pre-flight guards of a run: counts from time ratios that cannot fit are scene errors
// naming the keys; the estimate of rows, CSV bytes and steps against measured runs; the limits
// against a machine with little disk or memory (injected).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include "rfem/preflight.hpp"
#include "rfem/scene.hpp"
#include "rfem/simulation.hpp"
#include "rfem/validation.hpp"
#include "test_support.hpp"
#include "rfem/studies/trace_csv.hpp"

namespace rfem {
namespace {

// The message of the scene error that `overrides` of the spin-up give ("" if none).
std::string sceneErrorOf(const std::vector<std::string>& overrides) {
    try {
        loadScene(test::scenePath("spinup.toml"), overrides);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

std::string number(double v) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

const double kTiniest = std::numeric_limits<double>::denorm_min();
const double kLargest = std::numeric_limits<double>::max();

// time.end up to 1e308 and output_dt down to the smallest positive double: refused, both keys named.
TEST(PreflightOverflow, OutputCountBeyondTwoToThe52IsASceneError) {
    for (const std::string& o : std::vector<std::string>{"time.end=1e17", "time.end=1e19", "time.end=1e100", "time.end=" + number(kLargest),
                                 "time.output_dt=" + number(kTiniest), "time.output_dt=1e-300"}) {
        SCOPED_TRACE(o);
        const std::string e = sceneErrorOf({o, "solver.method=cvode-bdf"});
        EXPECT_NE(e.find("time.end"), std::string::npos) << e;
        EXPECT_NE(e.find("time.output_dt"), std::string::npos) << e;
        EXPECT_NE(e.find("2^52"), std::string::npos) << e;
    }
    // at the bound it is a valid scene
    const double bound = 0.01 * kMaxOutputIntervals;
    EXPECT_EQ(sceneErrorOf({"time.end=" + number(bound), "solver.method=cvode-bdf"}), "");
    EXPECT_NE(sceneErrorOf({"time.end=" + number(2.0 * bound), "solver.method=cvode-bdf"}), "");
}

// The largest valid values the message gives are valid, and just beyond them is not.
TEST(PreflightOverflow, MessageGivesTheLargestValidValues) {
    const std::string e = sceneErrorOf({"time.end=1e17", "solver.method=cvode-bdf"});
    const std::string key = "time.end ≤ ";
    const size_t at = e.find(key);
    ASSERT_NE(at, std::string::npos) << e;
    const double largest = std::strtod(e.c_str() + at + key.size(), nullptr);
    EXPECT_EQ(sceneErrorOf({"time.end=" + number(largest), "solver.method=cvode-bdf"}), "");
    EXPECT_NE(sceneErrorOf({"time.end=" + number(largest * (1 + 1e-12)), "solver.method=cvode-bdf"}), "");
}

// Fixed-step methods: a step count beyond 2^51 names solver.dt and time.end, down to the smallest dt.
TEST(PreflightOverflow, StepCountOfFixedStepMethodsIsBounded) {
    for (const char* method : {"gauss6", "radau5", "newmark", "rk4"}) {
        for (double dt : {kTiniest, 1e-300, 1e-20}) {
            SCOPED_TRACE(std::string(method) + " dt " + number(dt));
            const std::string e = sceneErrorOf({std::string("solver.method=") + method, "solver.dt=" + number(dt)});
            EXPECT_NE(e.find("solver.dt"), std::string::npos) << e;
            EXPECT_NE(e.find("time.end"), std::string::npos) << e;
            EXPECT_NE(e.find("2^51"), std::string::npos) << e;
        }
    }
    // adaptive methods do not use dt: any dt passes
    EXPECT_EQ(sceneErrorOf({"solver.method=cvode-bdf", "solver.dt=1e-300"}), "");
}

// integrate() refuses what validate() refuses: never a successful empty run.
TEST(PreflightOverflow, IntegrateRefusesAnOverflowingGrid) {
    Scene s = loadScene(test::scenePath("spinup.toml"), {"beam.n=2"});
    s.time.end = 1e17;
    const RunResult r = integrate(Model(s.model), s.solver, s.time);
    EXPECT_EQ(r.status, RunStatus::Invalid);
    EXPECT_NE(r.message.find("time.output_dt"), std::string::npos) << r.message;
    EXPECT_TRUE(r.samples.empty());
}

// Simulation::advanceTo over a span of more steps than fit fails rather than converting.
TEST(PreflightOverflow, AdvanceOverAnEnormousSpanFails) {
    const Scene s = loadScene(test::scenePath("spinup.toml"), {"beam.n=2", "solver.method=rk4", "solver.dt=1e-4"});
    const Model model(s.model);
    Simulation sim(model, s.solver, 0.01);
    EXPECT_THROW(sim.advanceTo(1e300), IntegrationError);
}

// Rows, CSV bytes and steps against measured runs (integrate's samples and steps, the CSV's
// length as written), within 10 % (rows and fixed steps exactly).
TEST(PreflightEstimate, RowsBytesAndStepsMatchMeasuredRuns) {
    struct Case {
        std::vector<std::string> overrides;
    };
    const std::vector<Case> cases = {
        {{"time.end=2"}},                                                     // gauss6, dt > output_dt
        {{"time.end=1", "solver.method=radau5", "solver.dt=0.004"}},          // dt < output_dt
        {{"time.end=0.5", "solver.method=newmark", "solver.dt=3e-3"}},        // rounded to divide 0.01
        {{"time.end=0.2", "solver.method=rk4", "solver.dt=1e-4"}},
        {{"time.end=0.2", "solver.method=dopri5", "solver.fixed_step=true", "solver.dt=1e-4"}},
        {{"time.end=1.234", "time.output_dt=0.1", "solver.method=newmark", "solver.dt=1e-3"}},  // a short last interval
        {{"time.end=1000", "time.output_dt=0.25", "beam.n=1", "solver.dt=0.5"}},  // long times in the CSV
    };
    for (const Case& c : cases) {
        std::string name;
        for (const std::string& o : c.overrides) name += o + " ";
        SCOPED_TRACE(name);
        const Scene s = loadScene(test::scenePath("spinup.toml"), c.overrides);
        PreflightRequest request;
        request.csvPath = "out.csv";
        const RunEstimate e = estimateRun(s.model, s.solver, s.time, request);
        const RunResult r = integrate(Model(s.model), s.solver, s.time);
        ASSERT_EQ(r.status, RunStatus::Ok) << r.message;
        EXPECT_EQ(e.outputRows, static_cast<double>(r.samples.size()));
        EXPECT_EQ(e.steps, static_cast<double>(r.stats.steps));
        const double bytes = static_cast<double>(studies::traceCsv(r).size());
        EXPECT_NEAR(e.csvBytes, bytes, 0.02 * bytes) << "measured " << bytes;
    }
}

// Adaptive methods: the steps are not known before the run, and the estimate says 0.
TEST(PreflightEstimate, AdaptiveStepsAreUnknown) {
    const Scene s = loadScene(test::scenePath("spinup.toml"), {"solver.method=cvode-bdf"});
    EXPECT_EQ(estimateRun(s.model, s.solver, s.time).steps, 0.0);
}

// A machine with the given disk and memory.
class FakeMachine final : public MachineFacts {
public:
    FakeMachine(double disk, double memory) : disk_(disk), memory_(memory) {}
    std::optional<std::uint64_t> freeDiskBytes(const std::string&) const override {
        return static_cast<std::uint64_t>(disk_);
    }
    std::optional<std::uint64_t> physicalMemoryBytes() const override { return static_cast<std::uint64_t>(memory_); }

private:
    double disk_, memory_;
};

// n = 10⁶ with gauss6: ~8.7 GB (8.70 kB per RFE), refused on an 8 GB machine, naming beam.n.
TEST(PreflightLimits, MillionRfesNeedMoreMemoryThanASmallMachine) {
    const Scene s = loadScene(test::scenePath("spinup.toml"), {"beam.n=1000000"});
    const PreflightReport big = preflight(s.model, s.solver, s.time, {}, FakeMachine(1e12, 64e9));
    EXPECT_NEAR(big.estimate.memoryBytes(), 8.7e9, 0.1e9);
    EXPECT_TRUE(big.refusals.empty());
    const PreflightReport small = preflight(s.model, s.solver, s.time, {}, FakeMachine(1e12, 8e9));
    ASSERT_EQ(small.refusals.size(), 1u);
    EXPECT_EQ(small.refusals[0].key, "beam.n");
    EXPECT_NE(small.refusals[0].message.find("8.71 GB"), std::string::npos) << small.refusals[0].message;
    EXPECT_NE(small.refusals[0].message.find("8 GB"), std::string::npos) << small.refusals[0].message;
}

// Samples kept by the caller count: 1e7 samples of 12n states at n = 100 are ~96 GB.
TEST(PreflightLimits, KeptSamplesCount) {
    const Scene s = loadScene(test::scenePath("spinup.toml"), {"beam.n=100", "time.end=1e5"});
    PreflightRequest request;
    request.bytesPerKeptSample = sampleBytes(100, true);
    const PreflightReport r = preflight(s.model, s.solver, s.time, request, FakeMachine(1e12, 16e9));
    EXPECT_NEAR(r.estimate.keptSampleBytes, (1e7 + 1) * (9600 + sizeof(Sample)), 1e3);  // t = 0 and 1e7 intervals
    ASSERT_EQ(r.refusals.size(), 1u);
    EXPECT_EQ(r.refusals[0].key, "time.end");
}

// A CSV larger than the free space is refused with its size; the thresholds warn.
TEST(PreflightLimits, CsvBeyondTheFreeSpaceIsRefused) {
    const Scene s = loadScene(test::scenePath("spinup.toml"), {"time.end=1e6"});
    PreflightRequest request;
    request.csvPath = "/somewhere/x.csv";
    const PreflightReport r = preflight(s.model, s.solver, s.time, request, FakeMachine(1e9, 64e9));
    ASSERT_EQ(r.refusals.size(), 1u);
    EXPECT_EQ(r.refusals[0].key, "time.end");
    EXPECT_NE(r.refusals[0].message.find(formatBytes(r.estimate.csvBytes)), std::string::npos);
    EXPECT_NE(r.refusals[0].message.find("/somewhere/x.csv"), std::string::npos);
    EXPECT_NEAR(r.estimate.csvBytes, 1e8 * 118, 0.05 * 1e8 * 118);
    ASSERT_EQ(r.warnings.size(), 2u);  // 1e8 rows; 2e7 steps above solver.max_steps
    EXPECT_EQ(r.warnings[0].key, "time.output_dt");
    EXPECT_EQ(r.warnings[1].key, "solver.max_steps");
    // on a big disk the same run is not refused
    EXPECT_TRUE(preflight(s.model, s.solver, s.time, request, FakeMachine(1e13, 64e9)).refusals.empty());
}

// A normal run: no finding at all.
TEST(PreflightLimits, ShippedScenesPassQuietly) {
    for (const char* name : {"deployment.toml", "spinup.toml", "uniform_spinup.toml", "roll_up.toml"}) {
        const Scene s = loadScene(test::scenePath(name));
        PreflightRequest request;
        request.csvPath = "out.csv";
        const PreflightReport r = preflight(s.model, s.solver, s.time, request);
        EXPECT_TRUE(r.refusals.empty()) << name;
        EXPECT_TRUE(r.warnings.empty()) << name;
    }
}

}  // namespace
}  // namespace rfem
