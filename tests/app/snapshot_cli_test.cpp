// `rfem snapshot` from the outside: exit statuses, clear errors, whole files or none, sequences.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "image_compare.hpp"
#include "render/png_text.hpp"
#include "cli_process.hpp"
#include "test_support.hpp"

// the file's own namespace: the unity build puts it beside the other snapshot tests
namespace rfem::snapshot_cli {
namespace {

const std::string kDir = "snapshot_cli_output";

std::string path(const std::string& name) {
    ::mkdir(kDir.c_str(), 0755);
    return kDir + "/" + name;
}

using test::fileExists, test::fileText;

// Runs `rfem snapshot <arguments>`; stderr goes to `errors`.
int snapshot(const std::string& arguments, std::string* errors = nullptr) {
    // one file per test: ctest runs the tests of this file in parallel processes
    const std::string errorFile =
        path(std::string("stderr-") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt");
    const int status = test::runCommand(std::string(RFEM_BINARY) + " snapshot " + arguments + " -q 2> " + errorFile);
    if (errors) *errors = fileText(errorFile);
    return status;
}

const std::string kSpinUp = test::scenePath("spinup.toml");

TEST(SnapshotCli, MissingAssetsAreSaidClearly) {
    std::string errors;
    const std::string out = path("no-assets.png");
    std::remove(out.c_str());
    const int status = test::runCommand("RFEM_ASSETS=/nonexistent/assets " + std::string(RFEM_BINARY) + " snapshot " +
                                        kSpinUp + " --time 0 --size 64x48 -q -o " + out + " 2> " + path("stderr-assets.txt"));
    EXPECT_EQ(status, 4);
    EXPECT_NE(fileText(path("stderr-assets.txt")).find("RFEM_ASSETS names no folder: /nonexistent/assets"), std::string::npos);
    EXPECT_FALSE(fileExists(out));
}

TEST(SnapshotCli, SmallSnapshotAtTimeZeroNeedsNoSolve) {
    const std::string out = path("rest.png");
    std::remove(out.c_str());
    ASSERT_EQ(snapshot(kSpinUp + " --time 0 --width 64 --height 48 -o " + out), 0);
    const render::RgbaImage image = render::readPngFile(out);
    EXPECT_EQ(image.width, 64);
    EXPECT_EQ(image.height, 48);
}

TEST(SnapshotCli, BadInputExitsWithTwoAndSaysWhy) {
    const std::string out = path("bad.png");
    struct Case {
        std::string arguments, mentions;
    };
    const Case cases[] = {
        {kSpinUp + " -o " + out, "--time"},
        {kSpinUp + " --time -1 -o " + out, "times must be"},
        {kSpinUp + " --times 0,x -o " + out, "--times: 'x'"},
        {kSpinUp + " --times 0,1 --every 0.5 -o " + out, "exclude"},
        {kSpinUp + " --time 1 --camera sideways -o " + out, "camera 'sideways'"},
        {kSpinUp + " --time 1 --camera 10,95,5 -o " + out, "elevation"},
        {kSpinUp + " --time 1 --magnify lots -o " + out, "--magnify"},
        {kSpinUp + " --time 1 --width 4 -o " + out, "image size"},
        {kSpinUp + " --time 1 -o " + path("bad.jpg"), ".png"},
        {kSpinUp + " --time 1 --traces x.csv -o " + out, "--plot"},
        {kSpinUp + " --time 1 --plot --traces " + path("missing.csv") + " -o " + out, "cannot read"},
        {kSpinUp + " --time 1 --set beam.n=-3 -o " + out, "beam.n"},
        {test::scenePath("no_such_scene.toml") + " --time 1 -o " + out, "no_such_scene"},
        {kSpinUp + " --time 0 -o " + path("no/such/dir/x.png"), "cannot write"},
    };
    for (const Case& c : cases) {
        std::remove(out.c_str());
        std::string errors;
        EXPECT_EQ(snapshot(c.arguments, &errors), 2) << c.arguments;
        EXPECT_NE(errors.find(c.mentions), std::string::npos) << c.arguments << " said: " << errors;
        EXPECT_FALSE(fileExists(out)) << c.arguments;
    }
}

TEST(SnapshotCli, FailedRunLeavesTheExistingFileAlone) {
    const std::string out = path("kept.png");
    std::ofstream(out) << "previous";
    std::string errors;
    EXPECT_EQ(snapshot(kSpinUp + " --time 1 --set solver.max_steps=3 -o " + out, &errors), 3) << errors;
    EXPECT_EQ(fileText(out), "previous");
    EXPECT_EQ(snapshot(kSpinUp + " --time 1 --camera nowhere -o " + out), 2);
    EXPECT_EQ(fileText(out), "previous");
}

TEST(SnapshotCli, TimesWriteANumberedSequence) {
    const std::string out = path("seq.png");
    for (int k = 0; k < 3; ++k) std::remove((kDir + "/seq_000" + std::to_string(k) + ".png").c_str());
    // options before the scene: the comma list must not swallow it
    ASSERT_EQ(snapshot("--times 0,0.5 " + kSpinUp + " --width 64 --height 48 -o " + out), 0);
    EXPECT_TRUE(fileExists(kDir + "/seq_0000.png"));
    EXPECT_TRUE(fileExists(kDir + "/seq_0001.png"));
    EXPECT_FALSE(fileExists(kDir + "/seq_0002.png"));
    EXPECT_FALSE(fileExists(out));
    ASSERT_EQ(snapshot(kSpinUp + " --time 0.5 --every 0.25 --width 64 --height 48 -o " + out), 0);
    EXPECT_TRUE(fileExists(kDir + "/seq_0002.png"));
}

// A snapshot records how it was made in its text chunks (README "Outputs").
TEST(SnapshotCli, PngRecordsItsProvenance) {
    const std::string out = path("provenance.png");
    std::remove(out.c_str());
    ASSERT_EQ(snapshot(kSpinUp + " --time 0 --width 64 --height 48 --set beam.n=3 -o " + out), 0);
    std::ifstream in(out, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    std::map<std::string, std::string> text;
    for (const auto& [key, value] : render::readPngText(bytes.str())) text[key] = value;
    EXPECT_EQ(text["Software"].rfind("rfem 0.", 0), 0u) << text["Software"];
    EXPECT_EQ(text["rfem:scene"], kSpinUp);
    EXPECT_EQ(text["rfem:scene-sha256"].size(), 64u);
    EXPECT_EQ(text["rfem:overrides"], "beam.n = 3");
    EXPECT_NE(text["rfem:settings"].find("\nbeam.n = 3\n"), std::string::npos) << text["rfem:settings"];
    EXPECT_EQ(render::readPngFile(out).width, 64);  // still an image
}

TEST(SnapshotCli, PlotFromTracesOfRfemRun) {
    const std::string csv = path("traces.csv"), out = path("plot.png");
    ASSERT_EQ(test::runCommand(std::string(RFEM_BINARY) + " run " + kSpinUp + " -q --set time.end=1 -o " + csv), 0);
    std::remove(out.c_str());
    ASSERT_EQ(snapshot(kSpinUp + " --time 0.8 --plot --traces " + csv + " --width 400 --height 300 -o " + out), 0);
    const render::RgbaImage image = render::readPngFile(out);
    EXPECT_EQ(image.width, 400);
    // not blank: the panel draws text and curves in several colours
    int bright = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) bright += image.at(x, y)[0] > 128 ? 1 : 0;
    EXPECT_GT(bright, 200);
}

TEST(SnapshotCli, BadTraceCsvIsBadInput) {
    const std::string csv = path("broken.csv");
    std::ofstream(csv) << "t,U2,U3,theta,U\n0,0,0,0,0\n0.1,zero,0,0,0\n";
    std::string errors;
    EXPECT_EQ(snapshot(kSpinUp + " --time 0.1 --plot --traces " + csv + " -o " + path("p.png"), &errors), 2);
    EXPECT_NE(errors.find("broken.csv:3"), std::string::npos) << errors;
}

}  // namespace
}  // namespace rfem::snapshot_cli
