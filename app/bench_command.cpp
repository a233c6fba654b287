#include "bench_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "rfem/studies/atomic_file.hpp"
#include "adequacy_report.hpp"
#include "bench/bench_charts.hpp"
#include "rfem/preflight.hpp"
#include "rfem/scene.hpp"
#include "render/png_text.hpp"
#include "rfem/studies/plan.hpp"
#include "rfem/studies/provenance.hpp"
#include "rfem/studies/report.hpp"
#include "rfem/studies/thread_executor.hpp"
#include "rfem/studies/work_precision.hpp"

namespace rfem::app {
namespace {

using namespace bench;
using namespace studies;

struct BadInput : std::runtime_error {
    using std::runtime_error::runtime_error;
};

std::vector<std::string> splitCommas(const std::string& text) {
    std::vector<std::string> parts;
    std::stringstream in(text);
    std::string part;
    while (std::getline(in, part, ','))
        if (!part.empty()) parts.push_back(part);
    return parts;
}

std::vector<std::string> parseMethods(const std::string& text) {
    const std::vector<std::string>& known = benchMethodNames();
    if (text.empty()) return known;  // the options' default: every method
    std::vector<std::string> methods = splitCommas(text);
    if (methods.empty()) throw BadInput("--methods: no method given");
    for (const std::string& m : methods)
        if (std::find(known.begin(), known.end(), m) == known.end()) {
            std::string valid;
            for (const std::string& k : known) valid += (valid.empty() ? "" : ", ") + k;
            throw BadInput("--methods: unknown method '" + m + "'; valid: " + valid);
        }
    return methods;
}

std::vector<int> parseNs(const std::string& text) {
    std::vector<int> ns;
    for (const std::string& part : splitCommas(text)) {
        char* end = nullptr;
        const long n = std::strtol(part.c_str(), &end, 10);
        if (*end != '\0' || n < 1 || n > 100000)
            throw BadInput("--n: '" + part + "' is not a number of RFEs in 1..100000");
        ns.push_back(static_cast<int>(n));
    }
    if (ns.empty()) throw BadInput("--n: no value given");
    return ns;  // the study sorts them
}

// The plan on stdout, each finished run on stderr.
class ConsoleProgress final : public ProgressSink {
public:
    void planned(const std::string& line) override { std::printf("%s\n", line.c_str()); }
    void finished(const BenchRecord& record, size_t done, size_t total) override {
        std::fprintf(stderr, "%s\n", progressLine(record, done, total).c_str());
    }
};

}  // namespace

int benchCommand(const BenchCommandOptions& options) {
    Scene scene;
    std::vector<std::string> methods;
    std::vector<int> ns;
    try {
        methods = parseMethods(options.methods);
        ns = parseNs(options.nList);
        if (!(options.budgetSeconds > 0.0)) throw BadInput("--budget: must be > 0 seconds");
        if (options.jobs < 1) throw BadInput("--jobs: must be >= 1");
        scene = loadScene(options.scenePath, options.overrides);
        if (options.outputDir.empty()) throw BadInput("-o: an output directory is required");
        std::error_code error;
        std::filesystem::create_directories(options.outputDir, error);
        if (!std::filesystem::is_directory(options.outputDir))
            throw BadInput("-o: cannot create the directory '" + options.outputDir + "'");
    } catch (const std::exception& e) {  // BadInput or SceneError
        std::cerr << "rfem bench: " << e.what() << "\n";
        return 2;
    }
    // the largest run of the study: the convergence reference, Newmark at the reference step and
    // twice the largest n, its samples kept; --jobs of them may run at once
    {
        Scene largest = scene;
        largest.model.n = 2 * ns.back();
        largest.solver.method = Method::Newmark;
        largest.solver.dt = referenceStep(scene.time.outputInterval);
        PreflightRequest request;
        request.bytesPerKeptSample = sampleBytes(largest.model.n, false);
        PreflightReport report = preflight(largest.model, largest.solver, largest.time, request);
        report.estimate.workspaceBytes *= options.jobs;
        report.estimate.keptSampleBytes *= options.jobs;
        const std::optional<std::uint64_t> memory = thisMachine().physicalMemoryBytes();
        if (memory && report.estimate.memoryBytes() > static_cast<double>(*memory)) {
            std::cerr << "rfem bench: the study's largest runs (Newmark at n = " << largest.model.n << ", dt = "
                      << largest.solver.dt << " s, " << options.jobs << " at a time) would need "
                      << formatBytes(report.estimate.memoryBytes()) << ", more than the "
                      << formatBytes(static_cast<double>(*memory))
                      << " of memory: give smaller --n, fewer --jobs or a shorter time.end\n";
            return 2;
        }
    }

    WorkPrecisionResult study;
    try {
        ThreadExecutor executor(options.jobs);
        ConsoleProgress console;
        study = runWorkPrecision(scene, {methods, ns, options.budgetSeconds, options.scenePath}, executor,
                                 options.quiet ? nullptr : &console);
    } catch (const std::invalid_argument& e) {
        std::cerr << "rfem bench: " << e.what() << "\n";
        return 2;
    } catch (const ReferenceRunFailed& e) {
        std::cerr << "rfem bench: " << e.what() << "\n";
        return 3;
    }
    std::printf("\n%s%s", study.referenceReport.c_str(), study.convergence.note.c_str());

    const std::filesystem::path dir(options.outputDir);
    // the scene as given and overridden; each row's method, n and setting are its own columns
    const Provenance provenance = provenanceOf(options.scenePath, options.overrides, scene);
    try {
        studies::writeFileAtomically((dir / "work_precision.csv").string(), benchCsv(study.records, csvComments(provenance)));
    } catch (const std::exception& e) {
        std::cerr << "rfem bench: " << e.what() << "\n";
        return 2;
    }
    try {
        const std::string title = scene.title.empty() ? "Work precision" : scene.title;
        const render::PngText text = pngText(provenance);
        studies::writeFileAtomically(
            (dir / "work_precision.png").string(),
            render::withPngText(render::encodePng(workPrecisionChart(study.records, study.ns, study.floors, title,
                                                                     caption(provenance))),
                                text));
        studies::writeFileAtomically(
            (dir / "convergence.png").string(),
            render::withPngText(render::encodePng(convergenceChart(study.convergence.points, study.convergence.title,
                                                                   caption(provenance))),
                                text));
    } catch (const std::exception& e) {
        std::cerr << "rfem bench: cannot render the charts: " << e.what() << "\n";
        return 4;
    }

    std::printf("\n%s\n", summaryTable(study.records, study.ns, study.floors).c_str());
    printAdequacyWarnings("bench", scene, Model(scene.model), study.peakRotation);
    std::printf("%s\nwrote %s, %s, %s\n", convergenceSummary(study.convergence).c_str(),
                (dir / "work_precision.csv").c_str(), (dir / "work_precision.png").c_str(),
                (dir / "convergence.png").c_str());
    return 0;
}

}  // namespace rfem::app
