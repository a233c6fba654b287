#include "bench_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "atomic_file.hpp"
#include "bench/bench_charts.hpp"
#include "rfem/scene.hpp"
#include "rfem/studies/plan.hpp"
#include "rfem/studies/reference.hpp"
#include "rfem/studies/report.hpp"
#include "rfem/studies/run_spec.hpp"
#include "rfem/studies/thread_executor.hpp"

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
    std::sort(ns.begin(), ns.end());
    ns.erase(std::unique(ns.begin(), ns.end()), ns.end());
    return ns;
}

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

    const double h = referenceStep(scene.time.outputInterval);
    const int convergenceN = 2 * ns.back();
    std::vector<RunSpec> referenceSpecs;
    std::vector<ReferencePlan> references;
    for (int n : ns) references.push_back(planReference(n, h, referenceSpecs));
    // HHT damping: average acceleration's Newton iteration fails on the spin-up at n = 48; the
    // small O(dt^2) error it adds is far below the discretisation errors this run judges
    const size_t convergenceIndex = referenceSpecs.size();
    referenceSpecs.push_back(newmarkReference(convergenceN, h, -0.05));

    // the sweep: one task per family and n; a family stops at its first timeout
    struct FamilyTask {
        int n;
        Family family;
        size_t first;  // index of its first record
    };
    std::vector<FamilyTask> familyTasks;
    size_t recordCount = 0;
    for (int n : ns) {
        ModelDefinition definition = scene.model;
        definition.n = n;
        const double limit = rk4StabilityLimit(estimateOmegaMax(Model(definition)));
        if (!options.quiet)
            std::printf("n = %d: omega_max = %.6g rad/s, RK4 stability limit 2*sqrt(2)/omega_max = %.4g s\n", n,
                        2.0 * std::sqrt(2.0) / limit, limit);
        for (const std::string& m : methods)
            for (Family& f : familiesOf(m, limit)) {
                familyTasks.push_back({n, f, recordCount});
                recordCount += f.points.size();
            }
    }

    std::vector<RunOutcome> referenceOutcomes(referenceSpecs.size()), sweep(recordCount);
    std::mutex printMutex;
    size_t finished = 0;
    const size_t totalRuns = referenceSpecs.size() + recordCount;
    auto report = [&](const BenchRecord& r) {
        if (options.quiet) return;
        std::lock_guard<std::mutex> lock(printMutex);
        ++finished;
        std::fprintf(stderr, "[%3zu/%zu] n = %-4d %-22s %-15s %-11s %8.3f s CPU\n", finished, totalRuns, r.n,
                     r.family.c_str(), r.setting.c_str(), benchStatusName(r.status).c_str(),
                     std::isfinite(r.cpuSeconds) ? r.cpuSeconds : 0.0);
    };

    std::vector<BudgetedTask> tasks;
    // biggest n first: the longest tasks start early and the two workers finish together
    for (size_t k = referenceSpecs.size(); k-- > 0;)
        tasks.push_back({options.budgetSeconds, [&, k](RunBudget& budget) {
            std::vector<RunOutcome> outcomes{runSpec(scene, options.scenePath, referenceSpecs[k], budget)};
            report(outcomes[0].record);
            return outcomes;
        }});
    for (size_t t = familyTasks.size(); t-- > 0;)
        tasks.push_back({options.budgetSeconds, [&, t](RunBudget& budget) {
            const FamilyTask& task = familyTasks[t];
            std::vector<RunOutcome> outcomes(task.family.points.size());
            bool overBudget = false;
            double previousCpu = 0.0;
            for (size_t i = 0; i < task.family.points.size(); ++i) {
                const SweepPoint& point = task.family.points[i];
                RunOutcome& out = outcomes[i];
                const double predicted = previousCpu * point.costOverPrevious;
                if (overBudget || predicted > options.budgetSeconds) {
                    out.record.method = task.family.method, out.record.family = task.family.label;
                    out.record.n = task.n, out.record.setting = point.setting;
                    out.record.status = BenchStatus::Timeout;
                    char why[160];
                    if (overBudget)
                        std::snprintf(why, sizeof why, "not run: a cheaper setting of this family exceeded the budget");
                    else
                        std::snprintf(why, sizeof why, "not run: predicted %.3g s CPU from the previous setting's %.3g s",
                                      predicted, previousCpu);
                    out.record.message = why;
                    overBudget = true;
                } else {
                    out = runSpec(scene, options.scenePath,
                                  {task.n, task.family.method, task.family.label, point.setting, point.overrides, true},
                                  budget);
                    overBudget = out.record.status == BenchStatus::Timeout;
                    previousCpu = out.record.cpuSeconds;
                }
                report(out.record);
            }
            return outcomes;
        }});
    ThreadExecutor executor(options.jobs);
    std::vector<std::vector<RunOutcome>> done = executor.run(tasks);
    for (size_t k = 0; k < referenceSpecs.size(); ++k) referenceOutcomes[k] = std::move(done[referenceSpecs.size() - 1 - k][0]);
    for (size_t t = 0; t < familyTasks.size(); ++t) {
        std::vector<RunOutcome>& outcomes = done[referenceSpecs.size() + familyTasks.size() - 1 - t];
        for (size_t i = 0; i < outcomes.size(); ++i) sweep[familyTasks[t].first + i] = std::move(outcomes[i]);
    }

    for (size_t k = 0; k < referenceOutcomes.size(); ++k) {
        const RunOutcome& r = referenceOutcomes[k];
        if (k != convergenceIndex && r.record.status != BenchStatus::Ok) {
            std::cerr << "rfem bench: the reference run " << r.record.method << " " << r.record.setting
                      << " at n = " << r.record.n << " did not succeed (" << benchStatusName(r.record.status)
                      << "): " << r.record.message << "\n";
            return 3;
        }
    }

    // references, their error estimates and the check against a second method
    std::vector<TipSeries> referenceTraces;
    std::vector<double> floors;
    std::printf("\nreference: newmark (average acceleration), Richardson extrapolation of dt = %.4g s and %.4g s\n",
                h, h / 2);
    for (const ReferencePlan& p : references) {
        Reference ref = evaluateReference(p, referenceOutcomes, sweep);
        std::printf("%s", ref.report.c_str());
        referenceTraces.push_back(std::move(ref.traces));
        floors.push_back(100 * ref.relativeError);
    }

    std::vector<BenchRecord> records;
    for (size_t i = 0; i < sweep.size(); ++i) {
        const size_t nIndex = static_cast<size_t>(std::find(ns.begin(), ns.end(), sweep[i].record.n) - ns.begin());
        measureErrors(sweep[i].record, sweep[i].traces, referenceTraces[nIndex]);
        records.push_back(sweep[i].record);
    }

    // discretisation: the reference at each n against newmark dt = h at twice the largest n
    // (if that run fails, against the largest n)
    const RunOutcome& finest = referenceOutcomes[convergenceIndex];
    const bool finestOk = finest.record.status == BenchStatus::Ok;
    const TipSeries& convergenceReference = finestOk ? finest.traces : referenceTraces.back();
    const int referenceN = finestOk ? convergenceN : ns.back();
    if (!finestOk)
        std::printf("the run at n = %d for the convergence chart %s (%s); compared against n = %d instead\n",
                    convergenceN, benchStatusName(finest.record.status).c_str(), finest.record.message.c_str(), referenceN);
    std::vector<ConvergencePoint> convergence;
    for (size_t k = 0; k < ns.size(); ++k)
        if (ns[k] != referenceN)
            convergence.push_back({ns[k], compareTraces(referenceTraces[k], convergenceReference).maxRel});
    char convergenceTitle[200];
    if (finestOk)
        std::snprintf(convergenceTitle, sizeof convergenceTitle,
                      "Discretisation error vs n: each n's reference against n = %d (newmark HHT a=-0.05, dt=%.3g s)",
                      referenceN, h);
    else
        std::snprintf(convergenceTitle, sizeof convergenceTitle,
                      "Discretisation error vs n: each n's reference against the reference at n = %d", referenceN);

    const std::filesystem::path dir(options.outputDir);
    try {
        writeFileAtomically((dir / "work_precision.csv").string(), benchCsv(records));
    } catch (const std::exception& e) {
        std::cerr << "rfem bench: " << e.what() << "\n";
        return 2;
    }
    try {
        const std::string title = scene.title.empty() ? "Work precision" : scene.title;
        writeFileAtomically((dir / "work_precision.png").string(), render::encodePng(workPrecisionChart(records, ns, floors, title)));
        writeFileAtomically((dir / "convergence.png").string(), render::encodePng(convergenceChart(convergence, convergenceTitle)));
    } catch (const std::exception& e) {
        std::cerr << "rfem bench: cannot render the charts: " << e.what() << "\n";
        return 4;
    }

    std::printf("\n%s\n", summaryTable(records, ns).c_str());
    std::printf("discretisation error (max over traces, relative) against n = %d:", referenceN);
    for (const ConvergencePoint& p : convergence)
        std::printf("  n = %d: %.2e", p.n, *std::max_element(p.maxRel.begin(), p.maxRel.end()));
    std::printf("\nwrote %s, %s, %s\n", (dir / "work_precision.csv").c_str(), (dir / "work_precision.png").c_str(),
                (dir / "convergence.png").c_str());
    return 0;
}

}  // namespace rfem::app
