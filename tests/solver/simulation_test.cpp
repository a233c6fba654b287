// The stepping API (simulation.hpp): integrate is built on it, a run may be cut into calls or
// restarted from a state, and wrong sizes or times are refused.
#include <gtest/gtest.h>

#include "rfem/simulation.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

TEST(Simulation, AdvancingOutputByOutputGivesIntegratesSamples) {
    for (const char* method : {"gauss6", "rk4", "cvode-bdf"}) {
        const Scene s = loadScene(test::scenePath("spinup.toml"),
                                  {"time.end=0.5", "beam.n=3", std::string("solver.method=") + method,
                                   std::string("solver.dt=") + (std::string(method) == "gauss6" ? "0.05" : "1e-4")});
        const Model model(s.model);
        RunControl keep;
        keep.keepStates = true;
        const RunResult r = integrate(model, s.solver, s.time, keep);
        ASSERT_EQ(r.status, RunStatus::Ok) << r.message;
        Simulation sim(model, s.solver, s.time.outputInterval);
        for (size_t k = 1; k < r.samples.size(); ++k) {
            sim.advanceTo(r.samples[k].t);
            ASSERT_EQ(sim.state(), r.samples[k].y) << method << " at t = " << r.samples[k].t;
        }
        EXPECT_EQ(sim.stats().steps, r.stats.steps);
        EXPECT_DOUBLE_EQ(sim.time(), s.time.end);
    }
}

TEST(Simulation, StartsFromAGivenTimeAndState) {
    const Scene s = loadScene(test::scenePath("spinup.toml"), {"time.end=1", "beam.n=3", "solver.method=rk4", "solver.dt=1e-4"});
    const Model model(s.model);
    Simulation whole(model, s.solver, s.time.outputInterval);
    whole.advanceTo(0.5);
    const std::vector<double> middle = whole.state();
    whole.advanceTo(1.0);
    // rk4 keeps no memory between steps: starting at 0.5 from that state continues exactly
    Simulation second(model, s.solver, s.time.outputInterval, 0.5, middle);
    second.advanceTo(1.0);
    EXPECT_EQ(second.state(), whole.state());
    // reset() does the same on a running simulation
    Simulation again(model, s.solver, s.time.outputInterval);
    again.advanceTo(0.2);
    again.reset(0.5, middle);
    again.advanceTo(1.0);
    EXPECT_EQ(again.state(), whole.state());
}

TEST(Simulation, RefusesWrongSizesAndTimes) {
    const Scene s = loadScene(test::scenePath("spinup.toml"), {"beam.n=3"});
    const Model model(s.model);
    EXPECT_THROW(Simulation(model, s.solver, 0.01, 0.0, std::vector<double>(5)), std::invalid_argument);
    Simulation sim(model, s.solver, 0.01);
    EXPECT_THROW(sim.advanceTo(0.0), std::invalid_argument);
    EXPECT_THROW(sim.reset(0.0, std::vector<double>(35)), std::invalid_argument);
    EXPECT_THROW(Simulation(model, s.solver, 0.0), std::invalid_argument) << "an output interval of 0";
}

}  // namespace
}  // namespace rfem
