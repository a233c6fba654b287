// rfem: the command-line front of the solver.
//   rfem run SCENE [-o traces.csv] [--set key=value ...]
//   rfem snapshot SCENE --time T -o out.png [--plot] [--camera iso] [--magnify 10] ...
//   rfem view [SCENE] [--set key=value ...] [--frames N --screenshot out.png]
//   rfem bench SCENE -o DIR [--methods m1,m2] [--n 6,12,24] [--budget S] [--set key=value ...]
//   rfem verify SCENE [-o DIR] [--set key=value ...]
// Exit status: 0 ok, 1 usage, 2 bad input, 3 numerical failure, 4 cannot render.
//
// This executable has no GL in it (and is linked statically where possible): `rfem run` starts in
// about a millisecond. The subcommands that draw are run by rfem-graphics, beside it, with the
// same arguments (graphics_main.cpp).
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <string>

#include "command_line.hpp"

namespace {

// The directory of the running executable, with a trailing slash ("" if unknown).
std::string executableDirectory() {
    char path[PATH_MAX];
    const ssize_t size = ::readlink("/proc/self/exe", path, sizeof path - 1);
    if (size <= 0) return "";
    const std::string exe(path, static_cast<size_t>(size));
    return exe.substr(0, exe.rfind('/') + 1);
}

// Replaces this process by rfem-graphics with the same arguments; returns only on failure.
int runInGraphicsExecutable(const char* command, char** argv) {
    const std::string graphics = executableDirectory() + "rfem-graphics";
    ::execv(graphics.c_str(), argv);
    std::fprintf(stderr, "rfem %s: cannot start %s: %s\n", command, graphics.c_str(), std::strerror(errno));
    return 4;
}

}  // namespace

int main(int argc, char** argv) {
    rfem::app::CommandLine cli;
    int status = 0;
    if (!cli.parse(argc, argv, status)) return status;
    if (*cli.runCmd) return rfem::app::runCommand(cli.run);
    for (CLI::App* drawing : {cli.snapshotCmd, cli.viewCmd, cli.benchCmd, cli.verifyCmd})
        if (*drawing) return runInGraphicsExecutable(drawing->get_name().c_str(), argv);
    return 1;
}
