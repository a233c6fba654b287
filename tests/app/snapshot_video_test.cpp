// `rfem snapshot --video`: the frames of --every piped to ffmpeg, checked with ffprobe (frame
// count and size, .mp4 and .gif); file names reach ffmpeg as one argument, never a shell; a
// failure leaves no video behind.
#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "image_compare.hpp"
#include "cli_process.hpp"
#include "test_support.hpp"

// the file's own namespace: the unity build puts it beside the other snapshot tests
namespace rfem::snapshot_video {
namespace {

const std::string kOutput = "snapshot_video_output";
const std::string kSpinUp = test::scenePath("spinup.toml");

std::string testName() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }

// A directory of the running test's own: ctest -j runs these tests at once, and one test's
// temporaries must not be counted by another's check for leftovers.
std::string testDir() {
    ::mkdir(kOutput.c_str(), 0755);
    const std::string dir = kOutput + "/" + testName();
    ::mkdir(dir.c_str(), 0755);
    return dir;
}

std::string path(const std::string& name) { return testDir() + "/" + name; }

using test::fileExists, test::fileText, test::shellQuoted;


int snapshot(const std::string& arguments, std::string* errors = nullptr) {
    const std::string errorFile = path("stderr-" + testName() + ".txt");
    const int status = test::runCommand(std::string(RFEM_BINARY) + " snapshot " + arguments + " -q 2> " + errorFile);
    if (errors) *errors = fileText(errorFile);
    return status;
}

// "frames,width,height" of the video's first stream, by ffprobe.
std::string probe(const std::string& video) {
    const std::string out = path("probe-" + testName() + ".txt");
    const std::string command = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                "stream=nb_read_frames,width,height -of csv=p=0:nk=1 " + shellQuoted(video) + " > " + out;
    if (test::runCommand(command) != 0) return "ffprobe failed";
    std::string text = fileText(out);
    while (!text.empty() && (text.back() == '\n' || text.back() == ',')) text.pop_back();
    return text;
}

// Files in the test's directory whose names hold `part` (temporaries left behind).
int filesContaining(const std::string& part) {
    int count = 0;
    DIR* dir = ::opendir(testDir().c_str());
    if (!dir) return 0;
    while (const dirent* e = ::readdir(dir))
        if (std::string(e->d_name).find(part) != std::string::npos) ++count;
    ::closedir(dir);
    return count;
}

bool haveFfmpeg() { return test::runCommand("command -v ffmpeg > /dev/null && command -v ffprobe > /dev/null") == 0; }

TEST(SnapshotVideo, TwoSecondClipHasTheFramesAndSizeInBothFormats) {
    if (!haveFfmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
    for (const std::string format : {"mp4", "gif"}) {
        const std::string video = path("clip." + format);
        std::remove(video.c_str());
        std::string errors;
        ASSERT_EQ(snapshot(kSpinUp + " --time 2 --every 0.1 --size 96x54 --samples 0 --video " + video, &errors), 0)
            << errors;
        // 0, 0.1, ..., 2.0 s: 21 frames
        EXPECT_EQ(probe(video), "96,54,21") << format;
        EXPECT_EQ(filesContaining(".part-"), 0);
    }
}

TEST(SnapshotVideo, AFileNameReachesFfmpegWholeAndRunsNothing) {
    if (!haveFfmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
    const std::string name = "my clip \"1\" 'a'; touch x.gif";
    const std::string video = path(name);
    std::remove(video.c_str());
    std::remove("x");
    std::remove("x.gif");
    std::string errors;
    ASSERT_EQ(snapshot(kSpinUp + " --time 0.3 --every 0.1 --size 32x32 --samples 0 --video " + shellQuoted(video), &errors), 0)
        << errors;
    EXPECT_TRUE(fileExists(video)) << video;
    EXPECT_EQ(probe(video), "32,32,4");
    EXPECT_FALSE(fileExists("x"));
    EXPECT_FALSE(fileExists("x.gif"));
    EXPECT_FALSE(fileExists(path("x.gif")));
}

TEST(SnapshotVideo, FailuresSayWhyAndLeaveNoVideo) {
    std::string errors;
    // a directory that does not exist
    EXPECT_EQ(snapshot(kSpinUp + " --time 0.2 --every 0.1 --size 32x32 --video " + path("no/such/dir/c.mp4"), &errors), 2);
    EXPECT_NE(errors.find("no directory"), std::string::npos) << errors;
    // a format ffmpeg is not asked for, and an odd size for H.264
    EXPECT_EQ(snapshot(kSpinUp + " --time 0.2 --every 0.1 --video " + path("c.avi"), &errors), 2);
    EXPECT_NE(errors.find(".mp4 or .gif"), std::string::npos) << errors;
    EXPECT_EQ(snapshot(kSpinUp + " --time 0.2 --every 0.1 --size 33x32 --video " + path("c.mp4"), &errors), 2);
    EXPECT_NE(errors.find("even width and height"), std::string::npos) << errors;
    // ffmpeg missing
    EXPECT_EQ(test::runCommand("PATH=/nonexistent " + std::string(RFEM_BINARY) + " snapshot " + kSpinUp +
                               " --time 0.2 --every 0.1 --size 32x32 -q --video " + path("c.mp4") + " 2> " +
                               path("stderr-missing.txt")),
              2);
    EXPECT_NE(fileText(path("stderr-missing.txt")).find("ffmpeg executable was not found"), std::string::npos);
    // ffmpeg killed while it encodes: a stand-in that dies at once
    const std::string killer = path("ffmpeg-killed.sh");
    std::ofstream(killer) << "#!/bin/sh\nkill -9 $$\n";
    ::chmod(killer.c_str(), 0755);
    const std::string video = path("killed.mp4");
    std::remove(video.c_str());
    EXPECT_EQ(test::runCommand("RFEM_FFMPEG=" + killer + " " + std::string(RFEM_BINARY) + " snapshot " + kSpinUp +
                               " --time 0.5 --every 0.1 --size 64x64 --samples 0 -q --video " + video + " 2> " +
                               path("stderr-killed.txt")),
              5);
    EXPECT_NE(fileText(path("stderr-killed.txt")).find("killed by signal 9"), std::string::npos)
        << fileText(path("stderr-killed.txt"));
    EXPECT_FALSE(fileExists(video));
    EXPECT_EQ(filesContaining(".part-"), 0);
    // no -o and no --video
    EXPECT_EQ(snapshot(kSpinUp + " --time 0.2", &errors), 2);
    EXPECT_NE(errors.find("either -o"), std::string::npos) << errors;
}

}  // namespace
}  // namespace rfem::snapshot_video
