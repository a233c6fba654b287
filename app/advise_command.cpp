#include "advise_command.hpp"

#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "rfem/scene.hpp"
#include "rfem/studies/advisor.hpp"
#include "rfem/studies/atomic_file.hpp"
#include "rfem/studies/scene_edit.hpp"
#include "rfem/studies/thread_executor.hpp"

namespace rfem::app {
namespace {

struct BadInput : std::runtime_error {
    using std::runtime_error::runtime_error;
};

std::array<bool, 4> parseTraces(const std::string& text) {
    std::array<bool, 4> on{};
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, ',');) {
        bool known = false;
        for (int k = 0; k < 4; ++k)
            if (part == studies::kTraceNames[k]) on[k] = known = true;
        if (!known) throw BadInput("--traces: unknown trace '" + part + "'; valid: U2, U3, theta, U (comma separated)");
    }
    if (!on[0] && !on[1] && !on[2] && !on[3]) throw BadInput("--traces: no trace given");
    return on;
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw BadInput("cannot read " + path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

double processCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void printRow(const char* title, const studies::BudgetRow& row, const std::array<bool, 4>& traces) {
    std::printf("%s: %s\n", title, row.label.c_str());
    std::fputs(studies::budgetTable(row, traces).c_str(), stdout);
    std::printf("  CPU of one run   %.4g s\n", row.cpuSeconds);
}

}  // namespace

int adviseCommand(const AdviseCommandOptions& options) {
    Scene scene;
    std::array<bool, 4> traces{};
    std::string sceneText;
    try {
        if (!(options.tolerance > 0.0 && options.tolerance < 1.0))
            throw BadInput("--tol: must be in (0, 1) (relative to each trace's peak), got " + std::to_string(options.tolerance));
        if (!(options.budgetSeconds > 0.0)) throw BadInput("--budget: must be > 0 seconds");
        if (options.jobs < 1) throw BadInput("--jobs: must be >= 1");
        traces = parseTraces(options.traces);
        scene = loadScene(options.scenePath, options.overrides);
        if (!options.writePath.empty()) sceneText = readFile(options.scenePath);
    } catch (const std::exception& e) {  // BadInput or SceneError
        std::cerr << "rfem advise: " << e.what() << "\n";
        return 2;
    }
    const std::timespec wallStart = [] {
        std::timespec ts{};
        clock_gettime(CLOCK_MONOTONIC, &ts);
        return ts;
    }();
    const double cpuStart = processCpuSeconds();
    studies::Advice advice;
    try {
        studies::ThreadExecutor executor(options.jobs);
        studies::AdviseOptions o;
        o.tolerance = options.tolerance, o.traces = traces, o.budgetSeconds = options.budgetSeconds;
        o.sceneName = options.scenePath;
        advice = studies::advise(scene, o, executor);
    } catch (const std::invalid_argument& e) {
        std::cerr << "rfem advise: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "rfem advise: " << e.what() << "\n";
        return 3;
    }
    std::timespec wallEnd{};
    clock_gettime(CLOCK_MONOTONIC, &wallEnd);
    const double wall = static_cast<double>(wallEnd.tv_sec - wallStart.tv_sec) +
                        1e-9 * static_cast<double>(wallEnd.tv_nsec - wallStart.tv_nsec);

    std::printf("scene     %s\n", scene.title.c_str());
    std::printf("%s\n", advice.truthNote.c_str());
    std::printf("models against the truth (max over time of |X - X_true| / peak |X_true|):\n");
    for (const std::string& line : advice.modelTable) std::printf("%s\n", line.c_str());
    std::printf("\nerrors: max over time of |X - X_true|, relative to the peak |X_true| (absolute in m or rad)\n\n");
    printRow("as given", advice.given, traces);
    std::printf("\n");
    printRow(advice.meetsTolerance ? "recommended" : "closest (does not meet --tol)", advice.recommended, traces);
    if (advice.given.cpuSeconds > 0.0 && advice.recommended.cpuSeconds > 0.0)
        std::printf("  speed-up         %.3gx against the scene as given\n", advice.given.cpuSeconds / advice.recommended.cpuSeconds);
    std::printf("\nreasoning\n");
    for (const std::string& line : advice.reasoning) std::printf("  %s\n", line.c_str());
    std::printf("\nchanges  ");
    if (advice.overrides.empty())
        std::printf(advice.meetsTolerance ? " none: the scene as given meets the tolerance at the lowest cost found"
                                          : " none: the scene as given is the closest");
    for (const std::string& ov : advice.overrides) std::printf(" --set %s", ov.c_str());
    std::printf("\nadvise    %d probe runs, %.1f s CPU in them; %.1f s CPU and %.1f s wall in all (%d jobs)\n", advice.probes,
                advice.probeCpuSeconds, processCpuSeconds() - cpuStart, wall, options.jobs);

    if (!options.writePath.empty()) {
        try {
            const std::string text = studies::applyKeyEdits(sceneText, advice.edits);
            parseScene(text, options.writePath, options.overrides);  // it must read back
            studies::writeFileAtomically(options.writePath, text);
            std::printf("wrote     %s\n", options.writePath.c_str());
            if (!options.overrides.empty())
                std::printf("note      it is the scene file with the advised keys: the --set options given here are "
                            "not in it (pass them again)\n");
        } catch (const std::exception& e) {
            std::cerr << "rfem advise: --write: " << e.what() << "\n";
            return 2;
        }
    }
    if (!advice.meetsTolerance) {
        std::printf("status    no model in reach meets --tol %g (exit 5)\n", options.tolerance);
        return 5;
    }
    std::printf("status    ok: the recommendation meets --tol %g\n", options.tolerance);
    return 0;
}

}  // namespace rfem::app
