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

// RunControl::energies = false leaves the samples' energies zero and changes nothing else (the
// state, the tips and the steps are the run with them); with them, the energies are the model's.
TEST(Simulation, SamplesWithoutEnergiesAreTheSameRun) {
    for (const char* coordinates : {"full", "planar"}) {
        const Scene s = loadScene(test::scenePath("uniform_spinup.toml"),
                                  {"time.end=0.5", "beam.n=5", std::string("model.coordinates=") + coordinates});
        const Model model(s.model);
        RunControl with, without;
        with.keepStates = without.keepStates = true;
        without.energies = false;
        const RunResult a = integrate(model, s.solver, s.time, with), b = integrate(model, s.solver, s.time, without);
        ASSERT_EQ(a.status, RunStatus::Ok) << a.message;
        ASSERT_EQ(b.samples.size(), a.samples.size());
        EXPECT_EQ(b.stats.rhsEvaluations, a.stats.rhsEvaluations);
        for (size_t k = 0; k < a.samples.size(); ++k) {
            ASSERT_EQ(b.samples[k].y, a.samples[k].y) << coordinates << " at t = " << a.samples[k].t;
            EXPECT_EQ(b.samples[k].tip.U2, a.samples[k].tip.U2);
            EXPECT_EQ(b.samples[k].energy.kinetic, 0.0);
            EXPECT_EQ(b.samples[k].energy.elastic, 0.0);
        }
        const Sample& last = a.samples.back();
        EXPECT_GT(last.energy.kinetic, 0.0) << coordinates;
        const double kinetic = model.energies(last.t, last.y.data()).kinetic;  // planar: its in-plane sum, to round-off
        EXPECT_NEAR(last.energy.kinetic, kinetic, 1e-12 * kinetic) << coordinates;
    }
}

// RunControl::elementRotations gives each sample the largest |φ| component of any RFE (the
// adequacy warnings' peak) without keeping its state; off, it is left zero.
TEST(Simulation, SamplesCarryTheirLargestElementRotation) {
    const Scene s = loadScene(test::scenePath("spinup.toml"), {"time.end=2", "beam.n=4"});
    const Model model(s.model);
    RunControl states, rotations;
    states.keepStates = true;
    rotations.elementRotations = true;
    const RunResult a = integrate(model, s.solver, s.time, states), b = integrate(model, s.solver, s.time, rotations);
    ASSERT_EQ(a.status, RunStatus::Ok) << a.message;
    ASSERT_EQ(b.samples.size(), a.samples.size());
    double peak = 0.0;
    for (size_t k = 0; k < a.samples.size(); ++k) {
        const std::vector<double>& y = a.samples[k].y;
        double largest = 0.0;
        for (int rfe = 0; rfe < s.model.n; ++rfe)
            for (int j = 3; j < 6; ++j) largest = std::max(largest, std::abs(y[12 * rfe + j]));
        EXPECT_EQ(b.samples[k].elementRotation, largest) << "at t = " << a.samples[k].t;
        EXPECT_TRUE(b.samples[k].y.empty());
        EXPECT_EQ(a.samples[k].elementRotation, 0.0);
        peak = std::max(peak, largest);
    }
    EXPECT_GT(peak, 1e-3);  // the link does turn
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
