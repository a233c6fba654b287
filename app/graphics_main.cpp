// rfem-graphics: the subcommands of rfem that draw (snapshot, view, bench and its charts), with
// the GL libraries linked in. `rfem` execs it with its own arguments, so it parses the same
// command line (command_line.hpp); it also runs `run`, like rfem.
#include <cstdio>

#include "command_line.hpp"

int main(int argc, char** argv) {
    rfem::app::CommandLine cli;
    int status = 0;
    if (!cli.parse(argc, argv, status)) return status;
    if (*cli.runCmd) return rfem::app::runCommand(cli.run);
    if (*cli.snapshotCmd) return rfem::app::snapshotCommand(cli.snapshot);
    if (*cli.viewCmd) return rfem::app::viewCommand(cli.view);
    if (*cli.benchCmd) return rfem::app::benchCommand(cli.bench);
    if (*cli.sweepCmd) {
        std::fprintf(stderr, "rfem-graphics: sweep is run by rfem-sweep (start it as rfem sweep)\n");
        return 1;
    }
    if (*cli.adviseCmd) return rfem::app::adviseCommand(cli.advise);
    if (*cli.verifyCmd) return rfem::app::verifyCommand(cli.verify);
    return 1;
}
