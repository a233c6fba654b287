// rfem: the command-line front of the solver.
//   rfem run SCENE [-o traces.csv] [--set key=value ...]
// Exit status: 0 ok, 1 usage, 2 bad input, 3 numerical failure.
#include <CLI/CLI.hpp>

#include "run_command.hpp"

int main(int argc, char** argv) {
    CLI::App cli{"rfem: flexible manipulator links by the Rigid Finite Element Method"};
    cli.require_subcommand(1);

    rfem::app::RunCommandOptions run;
    CLI::App* runCmd = cli.add_subcommand("run", "Integrate a scene headless and write its tip traces");
    runCmd->add_option("scene", run.scenePath, "Scene file (TOML)")->required();
    runCmd->add_option("-o,--output", run.outputPath, "CSV file for the traces t,U2,U3,theta,U,...");
    runCmd->add_option("--set", run.overrides, "Override a scene key: dotted.key=value (repeatable)");
    runCmd->add_flag("-q,--quiet", run.quiet, "No summary");

    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return cli.exit(e) == 0 ? 0 : 1;
    }
    if (*runCmd) return rfem::app::runCommand(run);
    return 1;
}
