// The trace CSV: streamed (studies::TraceCsvWriter, as rfem run writes it) equals the text of studies::traceCsv,
// reads back, and a writer that does not finish leaves no file.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <memory>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rfem/studies/trace_csv.hpp"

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
            studies::TraceCsvWriter writer(path);
            for (const Sample& s : r.samples) writer.add(s);
            writer.finish(r);
        }
        const std::string text = readFile(path);
        EXPECT_EQ(text, studies::traceCsv(r));
        EXPECT_EQ(text.find("# status: ") != std::string::npos, failed);
        const std::vector<Sample> back = studies::parseTraceCsv(text, path);
        ASSERT_EQ(back.size(), r.samples.size());
        EXPECT_NEAR(back[1234].tip.U2, r.samples[1234].tip.U2, 1e-13);
    }
    // unfinished: the old file stays, and no temporary is left
    {
        studies::TraceCsvWriter writer((dir / "traces.csv").string());
        writer.add(smallResult(false).samples[0]);
    }
    EXPECT_EQ(readFile(dir / "traces.csv"), studies::traceCsv(smallResult(true)));
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}), 1);
    std::filesystem::remove_all(dir);
}

// A file system that holds `capacity` bytes of the file: writes beyond it are short, then fail
// with ENOSPC; truncating the file frees its space.
studies::WriteCall diskOf(std::size_t capacity) {
    return [capacity](int fd, const void* data, std::size_t size) -> ssize_t {
        struct stat st {};
        ::fstat(fd, &st);
        const std::size_t used = static_cast<std::size_t>(st.st_size);
        const std::size_t room = capacity - std::min(capacity, used);
        if (room == 0) {
            errno = ENOSPC;
            return -1;
        }
        return ::write(fd, data, std::min(size, room));
    };
}

// The disk fills during a run: add() says so, finish() keeps the complete rows written and a
// final status line, renamed into place (for capacities that cut a row, or the status line).
TEST(TraceCsvDiskFull, KeepsTheCompleteRowsAndAStatusLine) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("rfem_disk_full_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const RunResult r = smallResult(false);
    const std::string full = studies::traceCsv(r);
    for (std::size_t capacity : {std::size_t{20}, std::size_t{5000}, std::size_t{40000}, std::size_t{100000},
                                 std::size_t{40000 + 50}}) {
        SCOPED_TRACE(capacity);
        const std::string path = (dir / "traces.csv").string();
        std::filesystem::remove(path);
        std::string error;
        {
            studies::TraceCsvWriter writer(path, diskOf(capacity));
            bool accepted = true;
            for (const Sample& s : r.samples) accepted = writer.add(s) && accepted;
            EXPECT_FALSE(accepted);
            writer.finish(r);
            error = writer.writeError();
        }
        EXPECT_NE(error.find("No space left on device"), std::string::npos) << error;
        ASSERT_TRUE(std::filesystem::exists(path));
        const std::string text = readFile(path);
        EXPECT_LE(text.size(), capacity);
        // whole lines only, a prefix of the full text, then the status line if it fitted
        if (capacity < 32) {  // not even the header fits: an empty file, in place
            EXPECT_EQ(text, "");
            continue;
        }
        ASSERT_FALSE(text.empty());
        EXPECT_EQ(text.back(), '\n');
        const std::size_t status = text.find("# status: failed: ");
        const std::string rows = text.substr(0, status == std::string::npos ? text.size() : status);
        EXPECT_EQ(full.compare(0, rows.size(), rows), 0);
        EXPECT_EQ(rows.empty() || rows.back() == '\n', true);
        if (status != std::string::npos) {
            EXPECT_NE(text.find("No space left on device", status), std::string::npos);
            EXPECT_EQ(text.find('\n', status), text.size() - 1);  // the last line
        }
        // at most one row's length plus the status line short of the capacity: nothing lost but the cut row
        if (capacity >= 5000) {
            EXPECT_NE(status, std::string::npos);
            EXPECT_GT(text.size() + 2 * 130 + 200, capacity);
            if (!rows.empty()) {
                EXPECT_NO_THROW(studies::parseTraceCsv(text, path));
            }
        }
        EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}), 1);
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rfem::app
