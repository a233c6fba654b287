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
#include "bench/bench_plan.hpp"
#include "bench/bench_report.hpp"
#include "bench/bench_study.hpp"
#include "rfem/scene.hpp"

namespace rfem::app {
namespace {

using namespace bench;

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

std::string setting(const char* key, double value) {
    char text[64];
    std::snprintf(text, sizeof text, "solver.%s=%.17g", key, value);
    return text;
}

// The reference at one n: Newmark (average acceleration) at steps 2h, h, h/2 dividing the
// output interval; Richardson on (h, h/2) is the reference, the same on (2h, h) estimates its
// error, and at small n dopri5 at rtol 1e-11 is an independent check.
struct ReferencePlan {
    int n = 0;
    size_t coarse = 0, mid = 0, fine = 0, check = 0;  // indices into the reference outcomes
    bool hasCheck = false;
};

constexpr int kLargestCheckedN = 6;  // dopri5 is stability-limited: its cost grows like n²

RunSpec newmarkReference(int n, double dt) {
    return {n, "newmark", "reference", "dt=" + shortNumber(dt),
            {"solver.method=newmark", setting("dt", dt), "solver.hht_alpha=0"}, false};
}

std::string describe(const char* what, const TraceComparison& c) {
    char text[256];
    std::snprintf(text, sizeof text, "%s: |dU2| %.2e m, |dU3| %.2e m, |dtheta| %.2e rad, |dU| %.2e m", what,
                  c.maxAbs[0], c.maxAbs[1], c.maxAbs[2], c.maxAbs[3]);
    return text;
}

double largestDisplacement(const TraceComparison& c) { return std::max({c.maxAbs[0], c.maxAbs[1], c.maxAbs[3]}); }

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

    // steps of the references: 2h, h, h/2 all divide the output interval, h <= 1e-4 s
    const double interval = scene.time.outputInterval;
    const double stepsPerInterval = 2.0 * std::ceil(interval / 2e-4);
    const double h = interval / stepsPerInterval;
    const int convergenceN = 2 * ns.back();

    std::vector<RunSpec> referenceSpecs;
    std::vector<ReferencePlan> references;
    for (int n : ns) {
        ReferencePlan p;
        p.n = n;
        p.coarse = referenceSpecs.size(), referenceSpecs.push_back(newmarkReference(n, 2 * h));
        p.mid = referenceSpecs.size(), referenceSpecs.push_back(newmarkReference(n, h));
        p.fine = referenceSpecs.size(), referenceSpecs.push_back(newmarkReference(n, h / 2));
        if (n <= kLargestCheckedN) {
            p.hasCheck = true, p.check = referenceSpecs.size();
            referenceSpecs.push_back({n, "dopri5", "check", "rtol=1e-11",
                                      {"solver.method=dopri5", "solver.rtol=1e-11", "solver.atol=1e-13",
                                       "solver.fixed_step=false"},
                                      false});
        }
        references.push_back(p);
    }
    // HHT damping: average acceleration's Newton iteration fails on the spin-up at n = 48; the
    // small O(dt^2) error it adds is far below the discretisation errors this run judges
    const size_t convergenceIndex = referenceSpecs.size();
    RunSpec convergenceSpec = newmarkReference(convergenceN, h);
    convergenceSpec.setting += " hht_alpha=-0.05";
    convergenceSpec.overrides.back() = "solver.hht_alpha=-0.05";
    referenceSpecs.push_back(convergenceSpec);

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
        tasks.push_back([&, k](RunBudget& budget) {
            referenceOutcomes[k] = runSpec(scene, options.scenePath, referenceSpecs[k], budget);
            report(referenceOutcomes[k].record);
        });
    for (size_t t = familyTasks.size(); t-- > 0;)
        tasks.push_back([&, t](RunBudget& budget) {
            const FamilyTask& task = familyTasks[t];
            bool overBudget = false;
            double previousCpu = 0.0;
            for (size_t i = 0; i < task.family.points.size(); ++i) {
                const SweepPoint& point = task.family.points[i];
                RunOutcome& out = sweep[task.first + i];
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
        });
    runBudgeted(tasks, options.jobs, options.budgetSeconds);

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
    std::printf("\nreference: newmark (average acceleration), Richardson extrapolation of dt = %.4g s and %.4g s\n",
                h, h / 2);
    for (const ReferencePlan& p : references) {
        referenceTraces.push_back(richardson(referenceOutcomes[p.mid].traces, referenceOutcomes[p.fine].traces));
        const TipSeries coarser = richardson(referenceOutcomes[p.coarse].traces, referenceOutcomes[p.mid].traces);
        TraceComparison estimate = compareTraces(coarser, referenceTraces.back());
        for (double& e : estimate.maxAbs) e /= 15.0;  // O(h^4): the finer pair is 16x closer
        double bestJudged = INFINITY;
        for (const RunOutcome& o : sweep)
            if (o.record.n == p.n && o.record.status == BenchStatus::Ok) {
                BenchRecord measured = o.record;
                measureErrors(measured, o.traces, referenceTraces.back());
                if (measured.status == BenchStatus::Ok) bestJudged = std::min(bestJudged, measured.maxDisplacementError());
            }
        std::printf("  n = %-4d %s\n", p.n, describe("error estimate (Richardson 2h,h vs h,h/2, /15)", estimate).c_str());
        if (p.hasCheck)
            std::printf("           %s\n",
                        describe("agreement with dopri5 rtol 1e-11",
                                 compareTraces(referenceOutcomes[p.check].traces, referenceTraces.back()))
                            .c_str());
        const double referenceError =
            p.hasCheck ? std::max(largestDisplacement(estimate),
                                  largestDisplacement(compareTraces(referenceOutcomes[p.check].traces, referenceTraces.back())))
                       : largestDisplacement(estimate);
        if (std::isfinite(bestJudged))
            std::printf("           smallest judged displacement error %.2e m: %.0fx the reference's%s\n", bestJudged,
                        referenceError > 0 ? bestJudged / referenceError : INFINITY,
                        bestJudged < 100 * referenceError ? " (less than 100x: errors below 100x are not resolved)" : "");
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
    std::snprintf(convergenceTitle, sizeof convergenceTitle,
                  "Discretisation error vs n: each n against n = %d (time integration error < 1e-6 of the peaks)",
                  referenceN);

    const std::filesystem::path dir(options.outputDir);
    try {
        writeFileAtomically((dir / "work_precision.csv").string(), benchCsv(records));
    } catch (const std::exception& e) {
        std::cerr << "rfem bench: " << e.what() << "\n";
        return 2;
    }
    try {
        const std::string title = scene.title.empty() ? "Work precision" : scene.title;
        writeFileAtomically((dir / "work_precision.png").string(), render::encodePng(workPrecisionChart(records, ns, title)));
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
