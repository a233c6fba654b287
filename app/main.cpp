// rfem: the command-line front of the solver.
//   rfem run SCENE [-o traces.csv] [--set key=value ...]
//   rfem snapshot SCENE --time T -o out.png [--plot] [--camera iso] [--magnify 10] ...
//   rfem view [SCENE] [--set key=value ...] [--frames N --screenshot out.png]
//   rfem bench SCENE -o DIR [--methods m1,m2] [--n 6,12,24] [--budget S] [--set key=value ...]
//   rfem sweep SCENE --vary KEY=SPEC [--vary ...] -o DIR [--zip] [--jobs N] [--metrics ...] [--plot M]
//   rfem verify SCENE [-o DIR] [--set key=value ...]
//   rfem advise SCENE [--tol 0.01] [--traces U2,U3,theta,U] [--budget S] [--write OUT.toml]
// Exit status: 0 ok, 1 usage, 2 bad input, 3 numerical failure, 4 cannot render, 5 (advise) no
// model in reach meets the tolerance, 130 (sweep) stopped before the end.
//
// This executable has no GL in it (and is linked statically where possible): `rfem run` starts in
// about a millisecond. The subcommands that draw are run by rfem-graphics, beside it, with the same arguments
// (graphics_main.cpp); sweep, which draws and links MPI, by rfem-sweep (sweep_main.cpp).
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

// Replaces this process by `executable` beside it with the same arguments; returns only on failure.
int runInExecutable(const char* executable, const char* command, char** argv) {
    const std::string path = executableDirectory() + executable;
    ::execv(path.c_str(), argv);
    std::fprintf(stderr, "rfem %s: cannot start %s: %s\n", command, path.c_str(), std::strerror(errno));
    return 4;
}

}  // namespace

int main(int argc, char** argv) {
    rfem::app::CommandLine cli;
    int status = 0;
    if (!cli.parse(argc, argv, status)) return status;
    if (*cli.runCmd) return rfem::app::runCommand(cli.run);
    if (*cli.adviseCmd) return rfem::app::adviseCommand(cli.advise);
    for (CLI::App* drawing : {cli.snapshotCmd, cli.viewCmd, cli.benchCmd, cli.verifyCmd})
        if (*drawing) return runInExecutable("rfem-graphics", drawing->get_name().c_str(), argv);
    if (*cli.sweepCmd) return runInExecutable("rfem-sweep", "sweep", argv);  // draws, and links MPI
    return 1;
}
