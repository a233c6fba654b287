// `rfem advise` end to end (its exit statuses, --write) and the adequacy warnings that `rfem run`
// prints after a run (rfem/adequacy.hpp).
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "rfem/scene.hpp"
#include "cli_process.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;

using rfem::test::Process;

using rfem::test::fileText;

class AdviseCli : public rfem::test::RfemCliTest {
protected:
    static std::string scene(const std::string& name) { return rfem::test::scenePath(name); }
};

TEST_F(AdviseCli, BadOptionsExitTwoNamingTheOption) {
    Process p = rfem("advise " + scene("spinup.toml") + " --tol 2");
    EXPECT_EQ(p.status, 2);
    EXPECT_NE(p.err.find("--tol: must be in (0, 1)"), std::string::npos) << p.err;
    p = rfem("advise " + scene("spinup.toml") + " --traces U2,phi");
    EXPECT_EQ(p.status, 2);
    EXPECT_NE(p.err.find("--traces: unknown trace 'phi'"), std::string::npos) << p.err;
    p = rfem("advise " + scene("spinup.toml") + " --budget 0");
    EXPECT_EQ(p.status, 2);
    p = rfem("advise " + (dir_ / "missing.toml").string());
    EXPECT_EQ(p.status, 2);
    EXPECT_NE(p.err.find("missing.toml"), std::string::npos) << p.err;
}

TEST_F(AdviseCli, NoModelInReachExitsFiveAndSaysWhatDominates) {
    const Process p = rfem("advise " + scene("spinup.toml") + " --set time.end=2 --tol 1e-7");
    EXPECT_EQ(p.status, 5) << p.out << p.err;
    EXPECT_NE(p.out.find("no model in reach meets"), std::string::npos) << p.out;
    EXPECT_NE(p.out.find("dominates"), std::string::npos) << p.out;
}

// Without a truth (the exact runs over n cut short by the budget) advise exits 3, says so in the
// runs' own words and asks for a larger --budget (AdvisorNoTruth in advisor_test: the failed runs'
// case, which does not ask for it). At n = 24 (exact probes at 12 … 96): the watchdog looks at the
// runs' CPU every 20 ms, and the exact runs at the scene's n = 3 and 6 now take about 11 and 21 ms,
// so they could end before it looked, leave a truth, and exit 5 (seen once in a fresh clone's run)
TEST_F(AdviseCli, NoTruthExitsThreeAskingForABudgetWhereItCutRunsShort) {
    const Process p = rfem("advise " + scene("spinup.toml") + " --set beam.n=24 --tol 0.01 --budget 0.002");
    EXPECT_EQ(p.status, 3) << p.out << p.err;
    EXPECT_NE(p.err.find("no truth to measure against; exact, n = "), std::string::npos) << p.err;
    EXPECT_NE(p.err.find("cancelled at t = "), std::string::npos) << p.err;
    EXPECT_NE(p.err.find("try a larger --budget"), std::string::npos) << p.err;
}

TEST_F(AdviseCli, WritesTheRecommendedSceneWithItsReasonsAndTheUsersComments) {
    const fs::path rec = dir_ / "rec.toml";
    const Process p = rfem("advise " + scene("spinup.toml") + " --set time.end=3 --tol 0.05 --write " + rec.string());
    ASSERT_EQ(p.status, 0) << p.out << p.err;
    for (const char* part : {"as given:", "recommended:", "predicted total", "CPU of one run", "speed-up", "reasoning"})
        EXPECT_NE(p.out.find(part), std::string::npos) << part << "\n" << p.out;
    const std::string text = fileText(rec);
    EXPECT_NE(text.find("# WII — spin-up"), std::string::npos) << "the user's comments are kept";
    EXPECT_NE(text.find("# rfem advise: "), std::string::npos) << text;
    // it reads back, and with the time of the probes it is the recommendation
    const rfem::Scene s = rfem::loadScene(rec.string(), {"time.end=3"});
    EXPECT_EQ(s.model.variant, rfem::Variant::Exact) << "θ: the small-angle model is ~10 % off within 3 s";
}

// The deployment under gravity: the paper's small-angle model turns its elements by radians,
// far past its range; rfem run said "status ok" and nothing else before.
TEST_F(AdviseCli, RunWarnsWhenTheSmallAngleModelLeavesItsRange) {
    Process p = rfem("run " + scene("deployment.toml") + " -q --set time.end=10 --set 'model.gravity=[0.0, 0.0, -9.81]'");
    EXPECT_EQ(p.status, 0) << p.err;
    EXPECT_NE(p.err.find("rfem run: warning: element rotations reach"), std::string::npos) << p.err;
    EXPECT_NE(p.err.find("model.variant = exact"), std::string::npos) << p.err;
    p = rfem("run " + scene("deployment.toml") + " -q --set time.end=10 --set 'model.gravity=[0.0, 0.0, -9.81]' --set model.variant=exact");
    EXPECT_EQ(p.status, 0) << p.err;
    EXPECT_EQ(p.err.find("warning: element rotations"), std::string::npos) << "exact has no small-angle range: " << p.err;
    p = rfem("run " + scene("deployment.toml") + " -q");
    EXPECT_EQ(p.err.find("warning"), std::string::npos) << "WI keeps its rotations small: " << p.err;
    // the linear variant spun past its first frequency diverges (exit 3), and says why
    p = rfem("run " + scene("spinup.toml") + " -q --set model.variant=linear");
    EXPECT_EQ(p.status, 3);
    EXPECT_NE(p.err.find("warning: linear variant: the joints spin at up to 6"), std::string::npos) << p.err;
}

}  // namespace
