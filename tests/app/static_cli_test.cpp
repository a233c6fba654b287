// `rfem run` with solver.method = "static", as a separate process: one output row (the
// equilibrium at t = 0), the residual and the iterations in the summary, exit 3 on buckling.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_process.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;

using rfem::test::Process;

Process run(const std::string& arguments) { return rfem::test::runRfemMerged(arguments); }

const char* kCantilever = R"(title = "cantilever"
[time]
end = 1.0
[beam]
n = 12
[[beam.segments]]
length = 8.0
E = 6.895e10
G = 2.6519e10
rho = 2766.67
F = 3.84e-4
J1 = 1.5e-7
J2 = 1.5e-7
kappa = 2.2e-7
[solver]
method = "static"
[[loads]]
x3 = 8.0
force = [10.0, 0.0, 0.0]
)";

TEST(StaticCli, OneRowTheResidualAndBuckling) {
    const fs::path dir = fs::temp_directory_path() / ("rfem_static_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path scene = dir / "cantilever.toml", csv = dir / "out.csv";
    std::ofstream(scene) << kCantilever;
    const Process ok = run("run " + scene.string() + " -o " + csv.string());
    ASSERT_EQ(ok.status, 0) << ok.out;
    EXPECT_NE(ok.out.find("residual"), std::string::npos) << ok.out;
    EXPECT_NE(ok.out.find("Newton iterations"), std::string::npos) << ok.out;
    // one data row, at t = 0, with the division's exact deflection P L³/(3EJ)(1 − 1/(4n²)) + P L/(GF)
    std::ifstream in(csv);
    std::string line, row;
    int rows = 0;
    while (std::getline(in, line))
        if (!line.empty() && line[0] != '#' && line[0] != 't') ++rows, row = line;
    ASSERT_EQ(rows, 1) << ok.out;
    double t = -1.0, u2 = 0.0;
    ASSERT_EQ(std::sscanf(row.c_str(), "%lf,%lf", &t, &u2), 2);
    EXPECT_EQ(t, 0.0);
    const double expected = 10.0 * 512.0 / (3 * 6.895e10 * 1.5e-7) * (1.0 - 1.0 / (4.0 * 144)) + 10.0 * 8.0 / (2.6519e10 * 3.84e-4);
    EXPECT_NEAR(-u2, expected, 1e-9 * expected);  // the nonlinear variant at 2 % of L

    // 2000 N of compression: five times Euler's π²EJ/(4L²) ≈ 399 N
    const Process buckled = run("run " + scene.string() + " --set 'loads[0].force=[0.0, 0.0, -2000.0]'" +
                                " --set 'loads[0].moment=[0.0, 0.01, 0.0]'");
    EXPECT_EQ(buckled.status, 3) << buckled.out;
    EXPECT_NE(buckled.out.find("buckles"), std::string::npos) << buckled.out;
    fs::remove_all(dir);
}

}  // namespace
