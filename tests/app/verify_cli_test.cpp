// `rfem verify SCENE -o DIR` end to end: the table printed, verify.csv and verify.png written,
// the frequencies' observed order 2 in the CSV; bad input exits 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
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

TEST(VerifyCli, WritesTheTableAndTheChart) {
    const fs::path dir = fs::temp_directory_path() / ("rfem_verify_cli_" + std::to_string(::getpid()));
    const Process p = run("verify " + rfem::test::scenePath("uniform_spinup.toml") + " -o " + dir.string());
    ASSERT_EQ(p.status, 0) << p.out;
    EXPECT_NE(p.out.find("first torsion frequency"), std::string::npos);
    ASSERT_TRUE(fs::exists(dir / "verify.csv"));
    ASSERT_TRUE(fs::exists(dir / "verify.png"));
    std::ifstream png(dir / "verify.png", std::ios::binary);
    char magic[8] = {};
    png.read(magic, 8);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG");
    // the observed orders of the frequencies at n = 96
    std::ifstream csv(dir / "verify.csv");
    std::string line;
    int frequencies = 0;
    while (std::getline(csv, line)) {
        if (line.rfind("96,", 0) != 0 || line.find("rad/s") == std::string::npos) continue;
        std::vector<std::string> fields;
        std::istringstream in(line);
        for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
        ASSERT_GE(fields.size(), 7u) << line;
        EXPECT_NEAR(std::stod(fields[6]), 2.0, 0.02) << line;
        ++frequencies;
    }
    EXPECT_EQ(frequencies, 3);
    fs::remove_all(dir);
    EXPECT_EQ(run("verify /nonexistent/scene.toml").status, 2);
}

}  // namespace
