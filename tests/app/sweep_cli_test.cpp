// `rfem sweep` as a separate process: the rows of a 2-key grid equal single `rfem run`s of the
// same points (metrics recomputed from their trace CSVs), bad --vary specs exit 2 naming the
// --vary, and the sweep under `mpirun -n 3` writes the CSV of `--jobs 1` (skipped with a
// message when MPI is absent).
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_process.hpp"
#include "rfem/studies/sweep_csv.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;

using rfem::studies::csvFields;
using rfem::test::fileText;

std::string quoted(const std::string& s) { return rfem::test::shellQuoted(s); }

// Rows of a CSV as column -> field; lines starting with '#' (comments, provenance) are skipped.
std::vector<std::map<std::string, std::string>> readCsv(const fs::path& p) {
    std::istringstream in(fileText(p));
    std::string line;
    std::vector<std::string> header;
    std::vector<std::map<std::string, std::string>> rows;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (header.empty()) {
            header = csvFields(line);
            continue;
        }
        const auto f = csvFields(line);
        EXPECT_EQ(f.size(), header.size()) << line;
        std::map<std::string, std::string> row;
        for (size_t k = 0; k < f.size() && k < header.size(); ++k) row[header[k]] = f[k];
        rows.push_back(row);
    }
    return rows;
}

// The CSV's text without its comment lines and without the column `drop`.
std::string withoutColumn(const fs::path& p, const std::string& drop) {
    std::istringstream in(fileText(p));
    std::string line, out;
    int dropped = -1;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        const auto f = csvFields(line);
        if (dropped < 0)
            for (size_t k = 0; k < f.size(); ++k)
                if (f[k] == drop) dropped = static_cast<int>(k);
        for (size_t k = 0; k < f.size(); ++k)
            if (static_cast<int>(k) != dropped) out += f[k] + "|";
        out += "\n";
    }
    return out;
}

using rfem::test::Process;

class SweepCli : public rfem::test::RfemCliTest {
protected:
    Process run(const std::string& command) const { return rfem::test::runCaptured(command, dir_); }
    std::string spinup() const { return quoted(rfem::test::scenePath("spinup.toml")); }
};

// A short spin-up: rate × duration of joint 2, 2 × 2 points.
const std::string kShort = " --set time.end=8 --set time.output_dt=0.02";
const std::string kRate = "base.joints[1].profile.rate", kDuration = "base.joints[1].profile.duration";

TEST_F(SweepCli, RowsOfATwoKeyGridEqualSingleRuns) {
    const fs::path out = dir_ / "grid";
    const Process p = rfem("sweep " + spinup() + kShort + " --vary '" + kRate + "=[3,6]' --vary '" + kDuration +
                           "=3:5:2' -o " + quoted(out.string()) + " --jobs 2 -q");
    ASSERT_EQ(p.status, 0) << p.err << p.out;
    const auto rows = readCsv(out / "sweep.csv");
    ASSERT_EQ(rows.size(), 4u);
    const double rates[] = {3, 3, 6, 6}, durations[] = {3, 5, 3, 5};  // the last key varies fastest
    for (size_t k = 0; k < 4; ++k) {
        const auto& row = rows[k];
        ASSERT_EQ(row.at("status"), "ok") << row.at("message");
        EXPECT_EQ(std::stod(row.at(kRate)), rates[k]);
        EXPECT_EQ(std::stod(row.at(kDuration)), durations[k]);
        const fs::path traces = dir_ / ("run" + std::to_string(k) + ".csv");
        const Process single = rfem("run " + spinup() + kShort + " --set " + kRate + "=" + row.at(kRate) + " --set " +
                                    kDuration + "=" + row.at(kDuration) + " -o " + quoted(traces.string()) + " -q");
        ASSERT_EQ(single.status, 0) << single.err;
        // the metrics again, from the run's CSV: peaks (first time of the largest |x|), half the
        // peak-to-peak after the joint comes to rest at t = duration, energies of the last row
        const auto samples = readCsv(traces);
        ASSERT_GT(samples.size(), 100u);
        const char* traceNames[] = {"U2", "U3", "theta", "U"};
        const char* units[] = {"m", "m", "rad", "m"};
        for (int c = 0; c < 4; ++c) {
            double peak = 0, peakTime = 0, lo = INFINITY, hi = -INFINITY;
            for (const auto& s : samples) {
                const double t = std::stod(s.at("t")), v = std::stod(s.at(traceNames[c]));
                if (std::abs(v) > peak) peak = std::abs(v), peakTime = t;
                if (t >= durations[k] - 1e-9) lo = std::min(lo, v), hi = std::max(hi, v);
            }
            const std::string name = traceNames[c], unit = units[c];
            const double tol = 1e-9;
            EXPECT_NEAR(std::stod(row.at("peak_" + name + "_" + unit)), peak, tol * peak) << name << " point " << k;
            EXPECT_NEAR(std::stod(row.at("t_peak_" + name + "_s")), peakTime, 1e-12) << name;
            EXPECT_NEAR(std::stod(row.at("residual_" + name + "_" + unit)), 0.5 * (hi - lo), tol * peak) << name;
        }
        EXPECT_EQ(std::stod(row.at("t_rest_s")), durations[k]);
        const double kinetic = std::stod(samples.back().at("kinetic")), elastic = std::stod(samples.back().at("elastic"));
        EXPECT_NEAR(std::stod(row.at("kinetic_end_J")), kinetic, 1e-9 * kinetic);
        EXPECT_NEAR(std::stod(row.at("elastic_end_J")), elastic, 1e-9 * elastic);
        EXPECT_GT(std::stol(row.at("steps")), 0);
    }
    const std::string png = fileText(out / "sweep.png");
    EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");  // the heat map
    // provenance: the CSV's comment lines and the chart's text chunks say how the sweep was made
    const std::string csv = fileText(out / "sweep.csv");
    EXPECT_NE(csv.find("\n# rfem "), std::string::npos) << csv.substr(0, 400);
    EXPECT_NE(csv.find("\n# scene sha256: "), std::string::npos);
    EXPECT_NE(csv.find("\n# overrides: time.end = 8; time.output_dt = 0.02\n"), std::string::npos);
    EXPECT_NE(csv.find("\n# vary: " + kRate + "=[3,6]\n"), std::string::npos);
    EXPECT_NE(png.find("rfem:scene-sha256"), std::string::npos);
}

// Runs that end before the joints come to rest have no residuals: the default chart of them is
// empty axes, and the command says so and why; a metric every point has draws without a word.
TEST_F(SweepCli, AnEmptyChartSaysWhy) {
    const std::string args = "sweep " + spinup() + " --vary beam.n=[3,4] --set time.end=2 --set time.output_dt=0.02";
    const Process empty = rfem(args + " -o " + quoted((dir_ / "empty").string()));
    ASSERT_EQ(empty.status, 0) << empty.err;
    EXPECT_TRUE(fs::exists(dir_ / "empty" / "sweep.png"));
    for (const auto& row : readCsv(dir_ / "empty" / "sweep.csv")) EXPECT_EQ(row.at("residual_U2_m"), "");
    EXPECT_NE(empty.err.find("the chart is empty: no point has a value of residual_U2_m"), std::string::npos) << empty.err;
    EXPECT_NE(empty.err.find("a longer time.end gives them"), std::string::npos) << empty.err;
    const Process drawn = rfem(args + " --plot peak_U2_m -o " + quoted((dir_ / "drawn").string()));
    ASSERT_EQ(drawn.status, 0) << drawn.err;
    EXPECT_EQ(drawn.err.find("the chart is empty"), std::string::npos) << drawn.err;
}

TEST_F(SweepCli, BadSpecsExit2NamingTheVary) {
    for (const std::string& vary : std::vector<std::string>{kDuration + "=2:4:0",  // empty range
                                   "beam.nn=[3,6]",           // unknown key
                                   "beam.n=[6, six]",         // a value of the wrong type
                                   kDuration + "=log:-1:4:3", // log of a negative
                                   "model.variant=[linear, curly]"}) {
        const Process p = rfem("sweep " + spinup() + " --vary '" + vary + "' -o " + quoted((dir_ / "bad").string()) + " -q");
        EXPECT_EQ(p.status, 2) << vary << ": " << p.err;
        EXPECT_NE(p.err.find("--vary " + vary + ":"), std::string::npos) << p.err;
        EXPECT_FALSE(fs::exists(dir_ / "bad" / "sweep.csv")) << vary;
    }
    const Process metric = rfem("sweep " + spinup() + " --vary beam.n=[3] --metrics peak_U2_m,bogus -o " +
                                quoted((dir_ / "bad").string()) + " -q");
    EXPECT_EQ(metric.status, 2);
    EXPECT_NE(metric.err.find("bogus"), std::string::npos) << metric.err;
}

TEST_F(SweepCli, MpiRanksWriteTheCsvOfOneThread) {
#ifndef RFEM_SWEEP_MPI
    GTEST_SKIP() << "rfem was built without MPI (libopenmpi-dev not found): the MPI sweep is not tested";
#else
    if (run("command -v mpirun").status != 0) GTEST_SKIP() << "mpirun not installed (openmpi-bin): the MPI sweep is not tested";
    const std::string args = " --vary '" + kRate + "=[2,4,6]' --vary '" + kDuration + "=log:1:4:3'" + kShort + " -q -o ";
    const Process one = rfem("sweep " + spinup() + args + quoted((dir_ / "one").string()) + " --jobs 1");
    ASSERT_EQ(one.status, 0) << one.err;
    const Process mpi = run("mpirun --allow-run-as-root --oversubscribe -n 3 " + quoted(RFEM_BINARY) + " sweep " + spinup() +
                            args + quoted((dir_ / "mpi").string()));
    ASSERT_EQ(mpi.status, 0) << mpi.err << mpi.out;
    EXPECT_EQ(readCsv(dir_ / "mpi" / "sweep.csv").size(), 9u);
    // identical row for row, but for the CPU times (a measurement)
    EXPECT_EQ(withoutColumn(dir_ / "mpi" / "sweep.csv", "cpu_s"), withoutColumn(dir_ / "one" / "sweep.csv", "cpu_s"));
#endif
}

}  // namespace
