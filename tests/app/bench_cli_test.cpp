// `rfem bench` as a separate process: a small study writes a well-formed CSV and both charts,
// the over-limit RK4 step is marked unstable, the CPU budget cancels runs, and bad input exits 2.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "render/png_image.hpp"
#include "render/png_text.hpp"
#include "cli_process.hpp"
#include "rfem/studies/sweep_csv.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;

using rfem::studies::csvFields;
using rfem::test::fileText;
using rfem::test::Process;
using rfem::test::shellQuoted;

// Rows of the CSV as column name -> field; the `#` comment lines (the provenance) before the
// header go to `comments`.
std::vector<std::map<std::string, std::string>> readCsv(const fs::path& p, std::vector<std::string>& header,
                                                        std::vector<std::string>* comments = nullptr) {
    std::istringstream in(fileText(p));
    std::string line;
    while (std::getline(in, line) && !line.empty() && line[0] == '#')
        if (comments) comments->push_back(line);
    header = csvFields(line);
    std::vector<std::map<std::string, std::string>> rows;
    while (std::getline(in, line)) {
        const auto fields = csvFields(line);
        EXPECT_EQ(fields.size(), header.size()) << line;
        std::map<std::string, std::string> row;
        for (size_t k = 0; k < fields.size() && k < header.size(); ++k) row[header[k]] = fields[k];
        rows.push_back(row);
    }
    return rows;
}

class BenchCli : public rfem::test::RfemCliTest {
protected:
    std::string spinup() const { return shellQuoted(rfem::test::scenePath("spinup.toml")); }
    fs::path out() const { return dir_ / "bench"; }
};

TEST_F(BenchCli, SmallStudyWritesTheCsvAndBothCharts) {
    const Process p = rfem("bench " + spinup() + " -o " + shellQuoted(out().string()) +
                           " --n 3 --methods rk4,newmark,arkode-dirk --set time.end=1 -q");
    ASSERT_EQ(p.status, 0) << p.err << p.out;
    std::vector<std::string> header, comments;
    const auto rows = readCsv(out() / "work_precision.csv", header, &comments);
    // the provenance before the header: version, scene, its hash, the overrides
    ASSERT_GE(comments.size(), 5u);
    EXPECT_EQ(comments[0].rfind("# rfem ", 0), 0u) << comments[0];
    EXPECT_EQ(comments[1], "# scene: " + rfem::test::scenePath("spinup.toml"));
    EXPECT_EQ(comments[2].rfind("# scene sha256: ", 0), 0u) << comments[2];
    const std::string sha = comments[2].substr(std::string("# scene sha256: ").size());
    EXPECT_EQ(sha.size(), 64u);
    EXPECT_EQ(comments[3], "# overrides: time.end = 1");
    EXPECT_NE(std::find(comments.begin(), comments.end(), "# setting: time.end = 1.0"), comments.end());
    for (const char* column : {"method", "n", "setting", "status", "rel_err_max", "abs_err_U2_m", "cpu_s", "steps",
                               "rhs_evals", "jacobian_evals"})
        EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
    ASSERT_EQ(rows.size(), 4u + 8u + 5u);  // rk4, newmark x 2 families, arkode-dirk
    for (const auto& row : rows) {
        EXPECT_EQ(row.at("n"), "3");
        const std::string& status = row.at("status");
        EXPECT_TRUE(status == "ok" || status == "unstable" || status == "unavailable") << status;
        if (row.at("method") == "rk4" && row.at("setting") == "dt=1.05*limit") {
            EXPECT_EQ(status, "unstable");  // above 2 sqrt(2) / omega_max
            EXPECT_EQ(row.at("message").rfind("unstable, as predicted: ", 0), 0u) << row.at("message");
            EXPECT_EQ(row.at("rel_err_max"), "");
        }
        if (row.at("method") == "newmark") {
            EXPECT_EQ(status, "ok");
            EXPECT_GT(std::stod(row.at("rel_err_max")), 0.0);
            EXPECT_LT(std::stod(row.at("rel_err_max")), 1.0);
            EXPECT_GT(std::stod(row.at("cpu_s")), 0.0);
        }
    }
    for (const char* png : {"work_precision.png", "convergence.png"}) {
        const rfem::render::RgbaImage image = rfem::render::readPngFile((out() / png).string());
        EXPECT_GT(image.width, 600) << png;
        EXPECT_GT(image.height, 600) << png;
        // the same provenance in its text chunks (CRCs checked as they are read)
        std::map<std::string, std::string> text;
        for (const auto& [key, value] : rfem::render::readPngText(fileText(out() / png))) text[key] = value;
        EXPECT_EQ("# " + text["Software"], comments[0]) << png;
        EXPECT_EQ(text["rfem:scene"], rfem::test::scenePath("spinup.toml")) << png;
        EXPECT_EQ(text["rfem:scene-sha256"], sha) << png;
        EXPECT_EQ(text["rfem:overrides"], "time.end = 1") << png;
        EXPECT_NE(text["rfem:settings"].find("\nsolver.method = "), std::string::npos) << png;
    }
    // the over-limit rk4 run is reported as the confirmation it is, not as a failure
    EXPECT_NE(p.out.find("n = 3    rk4 dt=1.05*limit: unstable, as predicted"), std::string::npos) << p.out;
    EXPECT_NE(p.out.find("fastest to a max tip displacement error <= 1e-5 m"), std::string::npos) << p.out;
}

TEST_F(BenchCli, RunsOverTheCpuBudgetAreCancelledAsTimeout) {
    // dopri5 is stability-limited: 30 s of the spin-up take far more than 0.05 s of CPU
    const Process p = rfem("bench " + spinup() + " -o " + shellQuoted(out().string()) +
                           " --n 3 --methods dopri5 --budget 0.05 -q");
    ASSERT_EQ(p.status, 0) << p.err << p.out;
    std::vector<std::string> header;
    const auto rows = readCsv(out() / "work_precision.csv", header);
    ASSERT_FALSE(rows.empty());
    for (const auto& row : rows) EXPECT_EQ(row.at("status"), "timeout") << row.at("setting");
    EXPECT_LT(std::stod(rows[0].at("cpu_s")), 1.0);  // cancelled soon after the budget
}

TEST_F(BenchCli, BadInputExits2WithAClearMessage) {
    struct Case {
        std::string args, expected;
    };
    const std::vector<Case> cases{
        {"--methods rk4,euler", "unknown method 'euler'"},
        {"--n 6,zero", "--n: 'zero' is not a number of RFEs"},
        {"--n 0", "--n: '0'"},
        {"--budget -1", "--budget: must be > 0"},
        {"--set beam.nn=3", "beam.nn"},
    };
    for (const Case& c : cases) {
        const Process p = rfem("bench " + spinup() + " -o " + shellQuoted(out().string()) + " " + c.args);
        EXPECT_EQ(p.status, 2) << c.args;
        EXPECT_NE(p.err.find(c.expected), std::string::npos) << c.args << ": " << p.err;
        EXPECT_FALSE(fs::exists(out() / "work_precision.csv")) << c.args;
    }
    const Process missing = rfem("bench /nonexistent/scene.toml -o " + shellQuoted(out().string()));
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.err.find("/nonexistent/scene.toml"), std::string::npos) << missing.err;
}

}  // namespace
