// The rfem command line, run as a separate process: traces CSV, overrides, exit statuses and
// the behaviour on bad input and on divergence.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "rfem/integrators.hpp"
#include "rfem/model.hpp"
#include "rfem/analysis.hpp"
#include "rfem/scene.hpp"
#include "cli_process.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;

using rfem::test::fileText, rfem::test::Process, rfem::test::shellQuoted;

void writeFile(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
}


// A CSV of traces: provenance comments, header, numeric rows, and comment lines (starting with '#').
struct Csv {
    std::vector<std::string> provenance;  // the '#' lines before the header
    std::string header;
    std::vector<std::vector<double>> rows;
    std::vector<std::string> comments;
    bool wellFormed = true;  // every data row parsed into as many numbers as the header has names
    std::string lastLine;
};

Csv parseCsv(const std::string& text) {
    Csv csv;
    std::istringstream in(text);
    std::string line;
    size_t columns = 0;
    while (std::getline(in, line)) {
        csv.lastLine = line;
        if (csv.header.empty() && !line.empty() && line[0] == '#') {
            csv.provenance.push_back(line);
            continue;
        }
        if (csv.header.empty()) {
            csv.header = line;
            columns = 1 + static_cast<size_t>(std::count(line.begin(), line.end(), ','));
            continue;
        }
        if (!line.empty() && line[0] == '#') {
            csv.comments.push_back(line);
            continue;
        }
        if (!csv.comments.empty()) csv.wellFormed = false;  // data after a comment
        std::vector<double> row;
        std::istringstream fields(line);
        std::string field;
        while (std::getline(fields, field, ',')) {
            char* end = nullptr;
            const double v = std::strtod(field.c_str(), &end);
            if (field.empty() || *end != '\0') csv.wellFormed = false;
            row.push_back(v);
        }
        if (row.size() != columns) csv.wellFormed = false;
        csv.rows.push_back(row);
    }
    return csv;
}

class Cli : public ::testing::Test {
protected:
    void SetUp() override {
        std::string templ = (fs::temp_directory_path() / "rfem-cli-test-XXXXXX").string();
        ASSERT_NE(::mkdtemp(templ.data()), nullptr);
        dir_ = templ;
    }
    void TearDown() override {
        std::error_code ignored;
        fs::remove_all(dir_, ignored);
    }

    // Runs `rfem ARGS` with stdout and stderr captured (in files beside, not inside, the work dir).
    Process rfem(const std::string& args) const {
        return rfem::test::runCaptured(shellQuoted(RFEM_BINARY) + " " + args, dir_);
    }

    static std::string scene(const std::string& name) { return shellQuoted(rfem::test::scenePath(name)); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    std::string quotedPath(const std::string& name) const { return shellQuoted(path(name)); }

    // Names of the files in the work directory.
    std::vector<std::string> files() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
        return names;
    }

    fs::path dir_;
};

// Checks a complete traces CSV of a run to `end` sampled every `dt`.
void expectCompleteTraces(const Csv& csv, double end, double dt) {
    EXPECT_EQ(csv.header.rfind("t,U2,U3,theta,U", 0), 0u) << csv.header;
    EXPECT_TRUE(csv.wellFormed);
    EXPECT_TRUE(csv.comments.empty()) << csv.lastLine;
    const size_t expectedRows = static_cast<size_t>(std::lround(end / dt)) + 1;
    ASSERT_EQ(csv.rows.size(), expectedRows);
    for (size_t i = 0; i < csv.rows.size(); ++i) {
        for (double v : csv.rows[i]) ASSERT_TRUE(std::isfinite(v)) << "row " << i;
        EXPECT_NEAR(csv.rows[i][0], static_cast<double>(i) * dt, 1e-9) << "row " << i;
        if (i > 0) {
            EXPECT_GT(csv.rows[i][0], csv.rows[i - 1][0]) << "row " << i;
        }
    }
    EXPECT_NEAR(csv.rows.back()[0], end, 1e-9);
}

class CliScene : public Cli, public ::testing::WithParamInterface<const char*> {};

// `rfem run SCENE -o out.csv --set time.end=0.5` exits 0 and writes 51 finite rows, t = 0, 0.01, …, 0.5.
TEST_P(CliScene, RunWritesWellFormedTraces) {
    const Process r = rfem("run " + scene(GetParam()) + " -o " + quotedPath("out.csv") + " --set time.end=0.5");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("status    ok, t = 0.5 of 0.5 s"), std::string::npos) << r.out;
    ASSERT_TRUE(fs::exists(path("out.csv")));
    expectCompleteTraces(parseCsv(fileText(path("out.csv"))), 0.5, 0.01);
    EXPECT_EQ(files(), std::vector<std::string>{"out.csv"});  // no temporary left behind
}

INSTANTIATE_TEST_SUITE_P(Scenes, CliScene, ::testing::Values("deployment.toml", "spinup.toml", "uniform_spinup.toml", "roll_up.toml"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                             std::string name = param.param;
                             return name.substr(0, name.find('.'));
                         });

// The CSV says how it was made (README "Outputs"): comment lines before the header with the
// version, the scene's path and SHA-256 (checked against sha256sum, an independent program),
// the overrides and every effective setting; the summary lists the overrides.
TEST_F(Cli, RunCsvRecordsItsProvenance) {
    const std::string spinup = rfem::test::scenePath("spinup.toml");
    const Process r = rfem("run " + scene("spinup.toml") + " -o " + quotedPath("out.csv") +
                           " --set beam.n=12 --set 'time.end = 0.2'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\noverrides beam.n = 12; time.end = 0.2\n"), std::string::npos) << r.out;
    const Csv csv = parseCsv(fileText(path("out.csv")));
    expectCompleteTraces(csv, 0.2, 0.01);
    ASSERT_GE(csv.provenance.size(), 5u);
    EXPECT_EQ(csv.provenance[0].rfind("# rfem 0.", 0), 0u) << csv.provenance[0];
    EXPECT_EQ(csv.provenance[1], "# scene: " + spinup);
    FILE* pipe = ::popen(("sha256sum " + shellQuoted(spinup)).c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    char digest[65] = {};
    ASSERT_EQ(std::fread(digest, 1, 64, pipe), 64u);
    ::pclose(pipe);
    EXPECT_EQ(csv.provenance[2], std::string("# scene sha256: ") + digest);
    EXPECT_EQ(csv.provenance[3], "# overrides: beam.n = 12; time.end = 0.2");
    const auto has = [&](const std::string& line) {
        return std::find(csv.provenance.begin(), csv.provenance.end(), line) != csv.provenance.end();
    };
    EXPECT_TRUE(has("# setting: beam.n = 12"));
    EXPECT_TRUE(has("# setting: time.end = 0.2"));
    EXPECT_TRUE(has("# setting: solver.method = \"gauss6\""));
    EXPECT_TRUE(has("# setting: beam.segments[1].e = 0.01875"));  // the second segment's offset
    // the settings alone, given back as --set, reproduce the scene that ran (beam.n = 12 among them)
    std::vector<std::string> overrides;
    for (const std::string& line : csv.provenance)
        if (line.rfind("# setting: ", 0) == 0) overrides.push_back(line.substr(11));
    const rfem::Scene asRun = rfem::loadScene(spinup, {"beam.n=12", "time.end=0.2"});
    EXPECT_EQ(rfem::sceneToToml(rfem::loadScene(spinup, overrides)),
              rfem::sceneToToml(asRun));
    const Process none = rfem("run " + scene("spinup.toml") + " --set time.end=0.1");
    EXPECT_NE(none.out.find("\noverrides time.end = 0.1\n"), std::string::npos) << none.out;
}

// --set beam.n=12 changes the run: the summary shows n = 12 and the traces differ from n = 6.
TEST_F(Cli, BeamNOverrideChangesTheRun) {
    const Process r6 = rfem("run " + scene("deployment.toml") + " -o " + quotedPath("n6.csv") + " --set time.end=0.5");
    const Process r12 = rfem("run " + scene("deployment.toml") + " -o " + quotedPath("n12.csv") +
                         " --set time.end=0.5 --set beam.n=12");
    ASSERT_EQ(r6.status, 0) << r6.err;
    ASSERT_EQ(r12.status, 0) << r12.err;
    EXPECT_NE(r6.out.find("n = 6 (36 DOFs)"), std::string::npos) << r6.out;
    EXPECT_NE(r12.out.find("n = 12 (72 DOFs)"), std::string::npos) << r12.out;
    const Csv c6 = parseCsv(fileText(path("n6.csv"))), c12 = parseCsv(fileText(path("n12.csv")));
    expectCompleteTraces(c12, 0.5, 0.01);
    ASSERT_EQ(c6.rows.size(), c12.rows.size());
    // Same maneuver, finer division: close but not identical tip traces.
    const double u2a = c6.rows.back()[1], u2b = c12.rows.back()[1];
    EXPECT_NE(u2a, u2b);
    EXPECT_NEAR(u2a, u2b, 0.1 * std::abs(u2b));
}

// A bad key exits 2, names the key on stderr (with a suggestion) and writes no output file.
TEST_F(Cli, BadKeyExits2AndWritesNothing) {
    const Process r = rfem("run " + scene("spinup.toml") + " -o " + quotedPath("out.csv") + " --set beam.nn=12");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("beam.nn"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("did you mean 'n'?"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--set"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("out.csv")));
    EXPECT_TRUE(files().empty());
}

// Planar coordinates on the paper's link are refused (exit 2) naming the condition and where:
// the shear-centre offset of segment 2, at its line; on Kane's uniform beam they run.
TEST_F(Cli, PlanarCoordinatesRefusedOnThePapersLinkNamingTheOffset) {
    const Process r = rfem("run " + scene("spinup.toml") + " -o " + quotedPath("out.csv") + " --set model.coordinates=planar");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("spinup.toml:"), std::string::npos) << r.err;  // file:line:column of e
    EXPECT_NE(r.err.find("beam.segments[1].e"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("shear-centre offset"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("out.csv")));
    const Process ok = rfem("run " + scene("uniform_spinup.toml") + " -q -o " + quotedPath("out.csv") +
                            " --set model.coordinates=planar --set time.end=1");
    EXPECT_EQ(ok.status, 0) << ok.err;
}

// A bad key leaves an existing output file untouched.
TEST_F(Cli, BadKeyLeavesExistingOutputUntouched) {
    const std::string previous = "t,U2,U3,theta,U\n0,1,2,3,4\n";
    writeFile(path("out.csv"), previous);
    const Process r = rfem("run " + scene("spinup.toml") + " -o " + quotedPath("out.csv") + " --set solver.rtol=2");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("solver.rtol"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(0, 1)"), std::string::npos) << r.err;
    EXPECT_EQ(fileText(path("out.csv")), previous);
    EXPECT_EQ(files(), std::vector<std::string>{"out.csv"});
}

// An error inside a scene file exits 2 and names file, line and key on stderr.
TEST_F(Cli, BadSceneFileNamesFileLineAndKey) {
    std::string text = fileText(rfem::test::scenePath("spinup.toml"));
    const size_t at = text.find("\ndt = 0.05") + 1;  // the [solver] table's dt
    ASSERT_NE(at, std::string::npos + 1);
    text.replace(at, 9, "dt = 0.05\njacobian = \"numerical\"");
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n')) + 1;
    writeFile(path("bad.toml"), text);
    const Process r = rfem("run " + quotedPath("bad.toml") + " -o " + quotedPath("out.csv"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("bad.toml:" + std::to_string(line) + ":"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("solver.jacobian"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("\"analytic\", \"difference\""), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("out.csv")));
}

// A scene file that does not exist exits 2 and names the file.
TEST_F(Cli, MissingSceneExits2) {
    const Process r = rfem("run " + quotedPath("nothing-here.toml") + " -o " + quotedPath("out.csv"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("nothing-here.toml"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("out.csv")));
}

// Usage errors (no subcommand, no scene) exit 1.
TEST_F(Cli, UsageErrorsExit1) {
    EXPECT_EQ(rfem("").status, 1);
    EXPECT_EQ(rfem("run").status, 1);
    EXPECT_EQ(rfem("run " + scene("spinup.toml") + " --no-such-option").status, 1);
}

// An output path that cannot be written exits 2 and names the path.
TEST_F(Cli, UnwritableOutputExits2) {
    const Process r = rfem("run " + scene("deployment.toml") + " -o " + quotedPath("no/such/dir/out.csv") +
                       " --set time.end=0.05");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("no/such/dir/out.csv"), std::string::npos) << r.err;
}

// --quiet prints no summary; without -o no file is written.
TEST_F(Cli, QuietPrintsNothing) {
    const Process r = rfem("run " + scene("deployment.toml") + " -q --set time.end=0.05");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_TRUE(files().empty());
}

// An explicit run prints the stability limit it was checked against: that of the solver's own
// estimate of ω_max, and 2√2/ω_max for RK4.
TEST_F(Cli, ExplicitRunPrintsItsStabilityLimit) {
    const Process r = rfem("run " + scene("spinup.toml") + " -o " + quotedPath("out.csv") +
                       " --set solver.method=rk4 --set solver.dt=3e-4 --set time.end=0.1");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string key = "stability ω_max = ";
    const size_t at = r.out.find(key);
    ASSERT_NE(at, std::string::npos) << r.out;
    double omega = 0.0, limit = 0.0;
    ASSERT_EQ(std::sscanf(r.out.c_str() + at + key.size(), "%lf rad/s: rk4 is stable for dt < %lf s", &omega, &limit), 2)
        << r.out.substr(at);
    const rfem::Model model(rfem::loadScene(rfem::test::scenePath("spinup.toml")).model);
    EXPECT_NEAR(omega, rfem::highestFrequency(model), 1e-5 * omega);
    EXPECT_NEAR(limit, 2.0 * std::sqrt(2.0) / omega, 1e-5 * limit);
}

// The method line gives the dt asked for, and the last step taken beside it where that differs:
// a dt of 3 ms is rounded to 2.5 ms to divide the 10-ms output interval. (A failed gauss6 run's
// last step, shortened where Newton failed, read as its dt before.)
TEST_F(Cli, MethodLineGivesTheDtAskedForAndTheLastStepApart) {
    const Process rounded = rfem("run " + scene("spinup.toml") +
                                 " --set solver.method=newmark --set solver.dt=0.003 --set time.end=0.1");
    ASSERT_EQ(rounded.status, 0) << rounded.err;
    EXPECT_NE(rounded.out.find("method    newmark, dt = 0.003 s (last step 0.0025 s), "), std::string::npos)
        << rounded.out;
    const Process whole = rfem("run " + scene("spinup.toml") + " --set time.end=0.1");
    ASSERT_EQ(whole.status, 0) << whole.err;
    EXPECT_NE(whole.out.find("method    gauss6, dt = 0.05 s, Newton"), std::string::npos) << whole.out;
}

// The spin-up's dt is one for gauss6; switching to newmark alone exceeds newmark's range, and
// the error says what to give (file, key, range and a dt that suits newmark).
TEST_F(Cli, MethodWithoutADtOfItsOwnNamesTheRemedy) {
    const Process r = rfem("run " + scene("spinup.toml") + " -o " + quotedPath("out.csv") + " --set solver.method=newmark");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("spinup.toml:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("solver.dt"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(0, 0.01]"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("5e-4, with --set solver.dt="), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("out.csv")));
}

// A modal run reports its truncation error: the tip traces against the full model's by the
// same DOPRI5 at the same tolerances. Keeping all 6n modes leaves only the integrators'
// differences (≤ 1e-6 m); keeping 6 of 36 (the rest held quasi-static) leaves their dynamics
// out (2.3 µm in U2 over the first 3 s, 58 times the former). The printed U2 figure is that
// of the two runs made here through the library.
TEST_F(Cli, ModalRunReportsItsTruncationError) {
    auto truncationU2 = [&](int modes) {
        const Process r = rfem("run " + scene("spinup.toml") + " -o " + quotedPath("out.csv") +
                           " --set solver.method=modal --set solver.rtol=1e-8 --set time.end=3 --set solver.modes=" +
                           std::to_string(modes));
        EXPECT_EQ(r.status, 0) << r.err;
        const std::string key = "truncation to " + std::to_string(modes) + " modes: max |modal − full| U2 ";
        const size_t at = r.out.find(key);
        double u2 = -1.0;
        EXPECT_NE(at, std::string::npos) << r.out;
        if (at != std::string::npos) {
            EXPECT_EQ(std::sscanf(r.out.c_str() + at + key.size(), "%lf m", &u2), 1);
        }
        return u2;
    };
    const double all = truncationU2(36), some = truncationU2(6);
    EXPECT_GE(all, 0.0);
    EXPECT_LT(all, 1e-6);
    EXPECT_GT(some, 1e-6);
    EXPECT_GT(some, 20.0 * all);

    const rfem::Scene modal = rfem::loadScene(rfem::test::scenePath("spinup.toml"),
                                              {"solver.method=modal", "solver.rtol=1e-8", "time.end=3", "solver.modes=6"});
    rfem::Scene full = modal;
    full.solver.method = rfem::Method::Dopri5;
    const rfem::Model model(modal.model);
    const rfem::RunResult a = rfem::integrate(model, modal.solver, modal.time), b = rfem::integrate(model, full.solver, full.time);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    double maxU2 = 0.0;
    for (size_t k = 0; k < a.samples.size(); ++k) maxU2 = std::max(maxU2, std::abs(a.samples[k].tip.U2 - b.samples[k].tip.U2));
    EXPECT_NEAR(some, maxU2, 1e-3 * maxU2);
}

// The linear variant of WII diverges (no centrifugal stiffening): exit 3, "diverged" with an
// explanation on stderr, and the traces up to the divergence with a final `# status:` line.
TEST_F(Cli, LinearSpinupDivergesWithPartialTraces) {
    const Process r = rfem("run " + scene("spinup.toml") + " -o " + quotedPath("out.csv") +
                       " --set model.variant=linear --set time.end=30");
    std::cout << "[ time     ] linear spin-up to divergence: " << r.seconds << " s wall\n";
    RecordProperty("divergence_run_seconds", std::to_string(r.seconds));
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_NE(r.err.find("diverged"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("exceeds the divergence limit"), std::string::npos) << r.err;  // what happened
    EXPECT_NE(r.err.find("linear variant"), std::string::npos) << r.err;                // and why
    EXPECT_NE(r.out.find("status    diverged"), std::string::npos) << r.out;

    ASSERT_TRUE(fs::exists(path("out.csv")));
    const Csv csv = parseCsv(fileText(path("out.csv")));
    EXPECT_EQ(csv.header.rfind("t,U2,U3,theta,U", 0), 0u);
    EXPECT_TRUE(csv.wellFormed);
    ASSERT_EQ(csv.comments.size(), 1u);
    EXPECT_EQ(csv.lastLine, csv.comments.back());  // the status line is the last line
    EXPECT_EQ(csv.lastLine.rfind("# status: diverged: ", 0), 0u) << csv.lastLine;
    EXPECT_NE(csv.lastLine.find("linear variant"), std::string::npos) << csv.lastLine;
    // Traces up to the divergence: regular, finite, stopping well before the end time.
    ASSERT_GT(csv.rows.size(), 100u);
    for (size_t i = 0; i < csv.rows.size(); ++i) {
        for (double v : csv.rows[i]) ASSERT_TRUE(std::isfinite(v)) << "row " << i;
        EXPECT_NEAR(csv.rows[i][0], static_cast<double>(i) * 0.01, 1e-9) << "row " << i;
    }
    const double tLast = csv.rows.back()[0];
    EXPECT_LT(tLast, 29.0);
    // The last rows show the blow-up the message reports: the tip far beyond elastic range.
    EXPECT_GT(std::abs(csv.rows.back()[1]), 1.0);
}

// A count that cannot fit: exit 2 naming both keys, never a successful empty run, nothing written.
TEST_F(Cli, PreflightOverflowingOutputCountExits2) {
    const Process r = rfem("run " + scene("spinup.toml") + " -o " + quotedPath("out.csv") + " --set time.end=1e17");
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.err.find("time.end"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("time.output_dt"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("status    ok"), std::string::npos) << r.out;
    EXPECT_TRUE(files().empty());
}

// A CSV larger than the disk: refused at once (exit 2) with its size, before any step.
TEST_F(Cli, PreflightCsvLargerThanTheDiskExits2AtOnce) {
    const Process r = rfem("run " + scene("spinup.toml") + " -o " + quotedPath("x.csv") + " --set time.end=1e12");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_LT(r.seconds, 1.0);
    EXPECT_NE(r.err.find("the traces would take 12.1 PB, 1e+14 rows"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("free on the file system of"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
    EXPECT_TRUE(files().empty());
}

double numberAfter(const std::string& text, const std::string& key) {
    const size_t at = text.find(key);
    EXPECT_NE(at, std::string::npos) << "no '" << key << "' in\n" << text;
    return at == std::string::npos ? -1.0 : std::strtod(text.c_str() + at + key.size(), nullptr);
}

// --dry-run prints rows, CSV bytes, steps and memory, writes nothing; the same run measures
// them: rows and CSV bytes of the file, steps of the summary (within 10 %, exact here).
TEST_F(Cli, PreflightDryRunMatchesTheRun) {
    for (const std::string& settings : {std::string(" --set time.end=5"), std::string(" --set time.end=0.3 --set solver.method=newmark --set solver.dt=1e-3")}) {
        SCOPED_TRACE(settings);
        const Process dry = rfem("run " + scene("spinup.toml") + " --dry-run -o " + quotedPath("out.csv") + settings);
        ASSERT_EQ(dry.status, 0) << dry.err;
        EXPECT_TRUE(files().empty());
        const Process run = rfem("run " + scene("spinup.toml") + " -o " + quotedPath("out.csv") + settings);
        ASSERT_EQ(run.status, 0) << run.err;
        const std::string text = fileText(path("out.csv"));
        const double rows = static_cast<double>(parseCsv(text).rows.size());
        EXPECT_EQ(numberAfter(dry.out, "estimate  rows "), rows);
        const double bytes = static_cast<double>(text.size());
        EXPECT_NEAR(numberAfter(dry.out, ", CSV "), bytes, 0.1 * bytes);
        EXPECT_EQ(numberAfter(dry.out, "estimate  steps "), numberAfter(run.out, "steps     "));
        EXPECT_GT(numberAfter(dry.out, "estimate  memory "), 1e6);
        fs::remove(path("out.csv"));
    }
}

// The memory estimate against the peak resident set of the process (GNU time), at an n where
// the link dominates, per method.
TEST_F(Cli, PreflightMemoryMatchesThePeakResidentSet) {
    if (std::system("/usr/bin/time -f %M true > /dev/null 2>&1") != 0) GTEST_SKIP() << "no GNU time";
    for (const char* settings : {"--set solver.method=gauss6 --set solver.dt=0.05", "--set solver.method=newmark --set solver.dt=1e-6",
                                 "--set solver.method=cvode-bdf", "--set solver.method=rk4 --set solver.dt=1e-7 --set solver.check_stability=false"}) {
        SCOPED_TRACE(settings);
        const std::string args = "run " + scene("spinup.toml") + " --set beam.n=30000 --set time.end=1e-6 --set time.output_dt=1e-6 " + settings;
        const Process dry = rfem(args + " --dry-run");
        ASSERT_EQ(dry.status, 0) << dry.err;
        const double estimate = numberAfter(dry.out, "estimate  memory ");
        const fs::path rss = dir_ / "rss.txt";
        const std::string command = "/usr/bin/time -o " + shellQuoted(rss.string()) + " -f %M " + shellQuoted(RFEM_BINARY) +
                                    " " + args + " -q > /dev/null 2>&1";
        ASSERT_EQ(std::system(command.c_str()), 0);
        const double measured = 1024.0 * std::strtod(fileText(rss).c_str(), nullptr);
        fs::remove(rss);
        std::cout << "[ memory   ] " << settings << ": estimate " << estimate << " B, peak resident " << measured << " B\n";
        EXPECT_NEAR(estimate, measured, 0.1 * measured);
    }
}

// The disk fills during a run (a 64 kB tmpfs, as root; skipped where mount is not permitted):
// without --force it is refused up front; with it, the run stops with exit 3, says so, and keeps
// its complete rows and a final status line.
TEST_F(Cli, PreflightDiskFullKeepsCompleteRows) {
    const fs::path mount = dir_ / "small";
    fs::create_directory(mount);
    if (std::system(("mount -t tmpfs -o size=64k tmpfs " + shellQuoted(mount.string()) + " 2>/dev/null").c_str()) != 0)
        GTEST_SKIP() << "cannot mount a tmpfs here";
    const std::string out = shellQuoted((mount / "out.csv").string());
    const Process refused = rfem("run " + scene("spinup.toml") + " -o " + out + " --set time.end=10");
    EXPECT_EQ(refused.status, 2) << refused.err;
    EXPECT_NE(refused.err.find("free on the file system"), std::string::npos) << refused.err;
    const Process r = rfem("run " + scene("spinup.toml") + " -o " + out + " --set time.end=10 --force");
    const std::string text = fileText(mount / "out.csv");
    std::system(("umount " + shellQuoted(mount.string())).c_str());
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
    const Csv csv = parseCsv(text);
    EXPECT_TRUE(csv.wellFormed);
    ASSERT_GT(csv.rows.size(), 100u);
    EXPECT_LT(csv.rows.size(), 1001u);
    for (size_t i = 0; i < csv.rows.size(); ++i) EXPECT_NEAR(csv.rows[i][0], 0.01 * static_cast<double>(i), 1e-9);
    ASSERT_EQ(csv.comments.size(), 1u);
    EXPECT_EQ(csv.lastLine.rfind("# status: failed: cannot write", 0), 0u) << csv.lastLine;
}

}  // namespace
