// One validation (validation.hpp): its ranges are the loader's, every caller gets its problems,
// and integrate and Simulation refuse what it rejects instead of running into undefined behaviour.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <cstdlib>
#include <sstream>

#include "rfem/simulation.hpp"
#include "rfem/validation.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

Scene spinUp() { return loadScene(test::scenePath("spinup.toml"), {"time.end=0.2"}); }

bool hasProblem(const std::vector<ValidationProblem>& problems, const std::string& key) {
    for (const ValidationProblem& p : problems)
        if (p.key == key) return true;
    return false;
}

TEST(Validation, EveryShippedSceneIsValid) {
    for (const char* name : {"spinup.toml", "deployment.toml", "uniform_spinup.toml", "roll_up.toml"}) {
        const Scene s = loadScene(test::scenePath(name));
        EXPECT_TRUE(validate(s.model, s.solver, s.time).empty()) << name << ": "
                                                                 << describeProblems(validate(s.model, s.solver, s.time));
    }
}

TEST(Validation, TheStructDefaultsAreValidAndAreTheFileDefaults) {
    ModelDefinition model;
    model.segments = test::paperSegments();
    EXPECT_TRUE(validate(model, SolverOptions{}, TimeGrid{}).empty());
    // a scene giving only the required keys reads the defaults of the structs
    const Scene s = parseScene(R"(
[time]
end = 30.0
[beam]
n = 6
[[beam.segments]]
length = 8.0
E = 6.895e10
G = 2.6519e10
rho = 2766.67
F = 3.84e-4
J1 = 1.5e-7
J2 = 1.5e-7
kappa = 2.2e-7
)", "defaults.toml");
    const Segment defaults;
    EXPECT_EQ(s.model.segments[0].a1, defaults.a1);
    EXPECT_EQ(s.model.segments[0].a2, defaults.a2);
    EXPECT_EQ(s.model.segments[0].e, defaults.e);
    EXPECT_EQ(s.model.segments[0].retardation, defaults.retardation);
    const SolverOptions o;
    EXPECT_EQ(s.solver.method, o.method);
    EXPECT_EQ(s.solver.jacobian, o.jacobian);
    EXPECT_EQ(s.solver.rtol, o.rtol);
    EXPECT_EQ(s.solver.atol, o.atol);
    EXPECT_EQ(s.solver.dt, o.dt);
    EXPECT_EQ(s.solver.maxOrder, o.maxOrder);
    EXPECT_EQ(s.solver.modes, o.modes);
    EXPECT_EQ(s.solver.maxSteps, o.maxSteps);
    EXPECT_EQ(s.time.outputInterval, TimeGrid{}.outputInterval);
    EXPECT_EQ(s.model.variant, ModelDefinition{}.variant);
}

// For every numeric key a scene file holds, a value outside its range is refused by the loader
// with validate()'s key and range: one set of ranges for both.
TEST(Validation, TheLoaderRefusesWhatTheRangesExclude) {
    const Scene scene = spinUp();
    const std::string text = sceneToToml(scene);
    // every "key = number" line of the written scene, with its table
    std::vector<std::string> keys;
    std::string table;
    std::map<std::string, int> arrays;
    // (plain string handling: std::regex trips GCC 12's maybe-uninitialized at -O1 with ASan)
    const auto isNumber = [](const std::string& v) {
        char* end = nullptr;
        std::strtod(v.c_str(), &end);
        return !v.empty() && end == v.c_str() + v.size();
    };
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (line.size() > 2 && line.front() == '[' && line.back() == ']') {
            const bool isArray = line.rfind("[[", 0) == 0;
            const std::string name = line.substr(isArray ? 2 : 1, line.size() - (isArray ? 4 : 2));
            if (isArray) {
                table = name + "[" + std::to_string(arrays[name]++) + "]";
            } else {
                table = name;  // a sub-table of the latest element of an array: [base.joints.profile]
                for (const auto& [array, count] : arrays)
                    if (name.rfind(array + ".", 0) == 0)
                        table = array + "[" + std::to_string(count - 1) + "]" + name.substr(array.size());
            }
            continue;
        }
        const size_t eq = line.find(" = ");
        if (eq != std::string::npos && isNumber(line.substr(eq + 3))) keys.push_back(table + "." + line.substr(0, eq));
    }
    ASSERT_GT(keys.size(), 30u);
    int refused = 0;
    for (const std::string& key : keys) {
        const ValueRange r = parameterRange(key, scene.model, scene.solver, scene.time);
        // a value just outside, or a non-finite one where the range is unbounded
        const double bad = std::isfinite(r.lo) ? r.lo - 1.0 : (std::isfinite(r.hi) ? r.hi + 1.0 : INFINITY);
        std::ostringstream value;
        value.precision(17);
        value << bad;
        const std::string assignment = key + "=" + (std::isinf(bad) ? std::string("inf") : value.str());
        try {
            parseScene(text, "scene.toml", {assignment});
            ADD_FAILURE() << assignment << " was accepted";
        } catch (const SceneError& e) {
            EXPECT_EQ(e.key(), key) << assignment << ": " << e.what();
            EXPECT_NE(std::string(e.what()).find(r.describe()), std::string::npos) << e.what();
            ++refused;
        }
    }
    EXPECT_EQ(refused, static_cast<int>(keys.size()));
}

TEST(Validation, ReportsEveryProblemByItsKey) {
    Scene s = spinUp();
    s.time.outputInterval = 0.0;
    s.solver.dt = -1.0;
    s.model.segments[1].E = std::nan("");
    s.model.segments[0].a1 = 0.5;
    PointLoad beyondTheTip;
    beyondTheTip.x3 = 9.0;  // L = 8 m
    s.model.loads.push_back(beyondTheTip);
    s.model.base.joints[1].profile.duration = 0.0;
    s.solver.rtol = 1.0;
    const auto problems = validate(s.model, s.solver, s.time);
    for (const char* key : {"time.output_dt", "solver.dt", "beam.segments[1].E", "beam.segments[0].a1", "loads[0].x3",
                            "base.joints[1].profile.duration", "solver.rtol"})
        EXPECT_TRUE(hasProblem(problems, key)) << key << " in " << describeProblems(problems);
    EXPECT_EQ(problems.size(), 7u) << describeProblems(problems);
}

// e = 2.1e11 (meant as E) was taken as an offset 1.4 times the distance to the Sun
TEST(Validation, AnOffsetFarOutsideTheSectionIsNamedAsAMixUp) {
    const std::string scene = test::scenePath("deployment.toml");
    try {
        loadScene(scene, {"beam.segments[1].e=2.1e11"});
        ADD_FAILURE() << "accepted";
    } catch (const SceneError& e) {
        EXPECT_EQ(e.key(), "beam.segments[1].e");
        EXPECT_NE(std::string(e.what()).find("was it meant for E or G?"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(loadScene(scene, {"beam.segments[1].e=0.05"})) << "a few section sizes are plausible";
    Scene s = loadScene(scene);
    s.model.segments[1].e = 0.9;  // 106 √F of segment 2 (√F = 8.5 mm)
    EXPECT_TRUE(hasProblem(validate(s.model, s.solver, s.time), "beam.segments[1].e"));
}

TEST(Validation, RangesThatDependOnOtherKeys) {
    Scene s = spinUp();
    s.solver.method = Method::Newmark;
    s.solver.dt = 2 * s.time.outputInterval;  // newmark steps at most one output interval
    EXPECT_TRUE(hasProblem(validate(s.model, s.solver, s.time), "solver.dt"));
    s.solver.method = Method::Gauss6;  // gauss6 spans outputs
    EXPECT_FALSE(hasProblem(validate(s.model, s.solver, s.time), "solver.dt"));
    s.solver.method = Method::Modal;
    s.model.variant = Variant::Exact;
    EXPECT_TRUE(hasProblem(validate(s.model, s.solver, s.time), "solver.method"));
    EXPECT_THROW(parameterRange("solver.method", s.model, s.solver, s.time), std::invalid_argument);
}

TEST(Validation, IntegrateRefusesInvalidSettingsWithAStatusOfItsOwn) {
    const Scene s = spinUp();
    const Model model(s.model);
    for (auto edit : std::vector<std::function<void(SolverOptions&, TimeGrid&)>>{
             [](SolverOptions& o, TimeGrid&) { o.dt = 0.0; },
             [](SolverOptions&, TimeGrid& t) { t.outputInterval = 0.0; },
             [](SolverOptions&, TimeGrid& t) { t.end = -1.0; },
             [](SolverOptions& o, TimeGrid&) { o.rtol = std::numeric_limits<double>::quiet_NaN(); },
         }) {
        SolverOptions o = s.solver;
        TimeGrid t = s.time;
        edit(o, t);
        const RunResult r = integrate(model, o, t);
        EXPECT_EQ(r.status, RunStatus::Invalid) << r.message;
        EXPECT_FALSE(r.message.empty());
        EXPECT_TRUE(r.samples.empty()) << "nothing is run";
        SolverOptions badStep = s.solver;
        badStep.dt = 0.0;
        EXPECT_THROW(Simulation(model, badStep, s.time.outputInterval), std::invalid_argument);
    }
    EXPECT_EQ(statusName(RunStatus::Invalid), "invalid");
}

}  // namespace
}  // namespace rfem
