// The trace CSV: streamed (TraceCsvWriter, as rfem run writes it) equals the text of traceCsv,
// reads back, and a writer that does not finish leaves no file.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "trace_csv.hpp"

namespace rfem::app {
namespace {

RunResult smallResult(bool failed) {
    RunResult r;
    for (int k = 0; k <= 2500; ++k) {  // more rows than the writer's buffer holds
        Sample s;
        s.t = 0.01 * k;
        s.tip = {0.3 * std::sin(s.t), -2e-2 * std::cos(3 * s.t), 1e-7 * k, -4e-4 * s.t};
        s.energy = {1.5 * s.t, 0.0};
        r.samples.push_back(s);
    }
    if (failed) {
        r.status = RunStatus::Failed;
        r.message = "gauss6: the Newton iteration did not converge\nin step 7";
    }
    return r;
}

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(TraceCsv, StreamedEqualsTextAndReadsBack) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("rfem_trace_csv_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    for (bool failed : {false, true}) {
        const RunResult r = smallResult(failed);
        const std::string path = (dir / "traces.csv").string();
        {
            TraceCsvWriter writer(path);
            for (const Sample& s : r.samples) writer.add(s);
            writer.finish(r);
        }
        const std::string text = readFile(path);
        EXPECT_EQ(text, traceCsv(r));
        EXPECT_EQ(text.find("# status: ") != std::string::npos, failed);
        const std::vector<Sample> back = parseTraceCsv(text, path);
        ASSERT_EQ(back.size(), r.samples.size());
        EXPECT_NEAR(back[1234].tip.U2, r.samples[1234].tip.U2, 1e-13);
    }
    // unfinished: the old file stays, and no temporary is left
    {
        TraceCsvWriter writer((dir / "traces.csv").string());
        writer.add(smallResult(false).samples[0]);
    }
    EXPECT_EQ(readFile(dir / "traces.csv"), traceCsv(smallResult(true)));
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}), 1);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rfem::app
