// Running the rfem executable from a test, as a user's shell would: its exit status and what it
// printed. RFEM_BINARY is defined by rfem_test (tests/CMakeLists.txt) when rfem is built.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rfem::test {

struct Process {
    int status = -1;  ///< The exit status; -1 if killed by a signal or not started.
    std::string out;  ///< Standard output (with standard error, for runMerged).
    std::string err;  ///< Standard error.
    double seconds = 0.0;  ///< Wall time of the run [s] (runCaptured).
};

/// `text` as one word of sh: in single quotes, with each ' written as '\''.
inline std::string shellQuoted(const std::string& text) {
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

inline bool fileExists(const std::filesystem::path& path) {
    std::error_code ignored;
    return std::filesystem::exists(path, ignored);
}

inline std::string fileText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// `command` run by the shell, its standard output and error captured apart through two files
/// named after `scratch` (removed afterwards).
inline Process runCaptured(const std::string& command, const std::filesystem::path& scratch) {
    const std::string out = scratch.string() + ".stdout", err = scratch.string() + ".stderr";
    Process p;
    const auto start = std::chrono::steady_clock::now();
    const int raw = std::system((command + " > " + shellQuoted(out) + " 2> " + shellQuoted(err)).c_str());
    p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    p.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    p.out = fileText(out), p.err = fileText(err);
    std::error_code ignored;
    std::filesystem::remove(out, ignored), std::filesystem::remove(err, ignored);
    return p;
}

#ifdef RFEM_BINARY
/// `rfem ARGUMENTS`, standard error merged into `out` (as a terminal shows them).
inline Process runRfemMerged(const std::string& arguments) {
    Process p;
    FILE* pipe = ::popen((std::string(RFEM_BINARY) + " " + arguments + " 2>&1").c_str(), "r");
    if (!pipe) return p;
    char buffer[4096];
    size_t got;
    while ((got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) p.out.append(buffer, got);
    const int status = ::pclose(pipe);
    p.status = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return p;
}

/// A fixture with a fresh temporary directory `dir_` (removed after the test) and `rfem(args)`.
class RfemCliTest : public ::testing::Test {
protected:
    void SetUp() override {
        std::string templ = (std::filesystem::temp_directory_path() / "rfem-cli-test-XXXXXX").string();
        ASSERT_NE(::mkdtemp(templ.data()), nullptr);
        dir_ = templ;
    }
    void TearDown() override {
        std::error_code ignored;
        std::filesystem::remove_all(dir_, ignored);
    }
    /// `rfem ARGS`, its outputs captured apart.
    Process rfem(const std::string& args) const { return runCaptured(shellQuoted(RFEM_BINARY) + " " + args, dir_); }

    std::filesystem::path dir_;
};
#endif

}  // namespace rfem::test
