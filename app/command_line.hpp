// The command line of rfem, shared by its three executables: `rfem` runs `run` itself, hands
// the subcommands that draw (snapshot, view, bench with its charts) to `rfem-graphics` and
// `sweep` (it draws its chart and links MPI) to `rfem-sweep`, so that `rfem run` never loads
// the GL or MPI libraries (main.cpp). All parse the same options.
#pragma once

#include <CLI/CLI.hpp>

#include "advise_command.hpp"
#include "bench_command.hpp"
#include "run_command.hpp"
#include "snapshot_command.hpp"
#include "sweep_command.hpp"
#include "verify_command.hpp"
#include "view_command.hpp"

namespace rfem::app {

struct CommandLine {
    CommandLine();
    CommandLine(const CommandLine&) = delete;
    CommandLine& operator=(const CommandLine&) = delete;

    /// Parses argv; false when the process should end at once with `status` (--help: 0,
    /// a usage error, printed: 1).
    bool parse(int argc, char** argv, int& status);

    CLI::App app{"rfem: flexible manipulator links by the Rigid Finite Element Method"};
    RunCommandOptions run;
    SnapshotCommandOptions snapshot;
    ViewCommandOptions view;
    BenchCommandOptions bench;
    SweepCommandOptions sweep;
    AdviseCommandOptions advise;
    VerifyCommandOptions verify;
    CLI::App* runCmd = nullptr;
    CLI::App* snapshotCmd = nullptr;
    CLI::App* viewCmd = nullptr;
    CLI::App* benchCmd = nullptr;
    CLI::App* sweepCmd = nullptr;
    CLI::App* adviseCmd = nullptr;
    CLI::App* verifyCmd = nullptr;
};

}  // namespace rfem::app
