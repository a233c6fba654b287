// rfem-sweep: `rfem sweep`, with the offscreen chart and, when built with it, MPI. `rfem` execs
// it with its own arguments (main.cpp), so it parses the same command line; under mpirun every
// rank's `rfem` becomes an rfem-sweep process.
#include <cstdio>

#include "command_line.hpp"

int main(int argc, char** argv) {
    rfem::app::CommandLine cli;
    int status = 0;
    if (!cli.parse(argc, argv, status)) return status;
    if (*cli.sweepCmd) return rfem::app::sweepCommand(cli.sweep);
    std::fprintf(stderr, "rfem-sweep runs only `sweep`; start the other commands as rfem COMMAND\n");
    return 1;
}
