// The pre-flight estimate of a run and its limits (preflight.hpp).
#include "rfem/preflight.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rfem {
namespace {

// A resident process before any model: the static rfem, its scene and buffers.
constexpr double kProcessBytes = 2.6e6;

// Peak resident bytes per RFE of a run: the model, the state and the driver's copies, and the
// method's work vectors, Jacobian and factorisations. Measured (GNU time's maximum resident set,
// n = 20 000 and 40 000 against n = 10, linear to 0.1 %; the Newton systems' 864 B per RFE of
// kept A blocks taken off newmark, twice off the collocation methods, since factor() keeps none); Cli.PreflightMemoryMatchesThePeakResidentSet
// (tests/app/cli_test.cpp) measures them again at another n.
double bytesPerRfe(const ModelDefinition& model, const SolverOptions& solver) {
    double bytes = 0.0;
    switch (solver.method) {
        case Method::Rk4: bytes = 1117; break;      // five stage vectors of 12n
        case Method::Dopri5: bytes = 2076; break;   // seven stages and the dense output
        case Method::Newmark: bytes = 5583; break;  // block-tridiagonal Jacobian and its LU (6 × 6 blocks)
        case Method::Gauss6:
        case Method::Radau5: bytes = 8703; break;   // Jacobian, real S and the split complex S with their LU, stages
        case Method::CvodeBdf: bytes = 1506; break; // banded matrix of the structured solver
        case Method::ArkodeDirk: bytes = 2663; break;
        case Method::Modal: bytes = 1117; break;    // plus the dense eigen-decomposition, below
        case Method::Static: bytes = 6447; break;   // sparse tangent and its LU, like newmark's
    }
    // the frequency analysis before an explicit run (power iteration on the sparse K)
    if (solver.checkStability && fixedStepExplicit(solver)) bytes += 1274;
    // the exact variant's difference-quotient Jacobian by colours
    if (model.variant == Variant::Exact && methodInfo(solver.method).stabilityRadius == 0.0) bytes += 360;
    return bytes;
}

// The length of "%.10g" of t (the CSV's time column).
double timeColumnLength(double t) {
    char text[40];
    return static_cast<double>(std::snprintf(text, sizeof text, "%.10g", t));
}

// Mean length of a CSV row [B] over the output times (sampled at 65 of them): the time, four
// tip values "%.12e" (18 characters, 19 when negative: half of them are taken to be), two
// energies "%.9e" (15, never negative), six commas and the newline.
double meanRowBytes(const TimeGrid& time, double intervals) {
    const int samples = 64;
    double timeLength = 0.0;
    for (int k = 0; k <= samples; ++k) {
        const double i = std::round(intervals * k / samples);
        timeLength += timeColumnLength(std::min(time.end, i * time.outputInterval));
    }
    return timeLength / (samples + 1) + 4 * 18.5 + 2 * 15.0 + 7.0;
}

constexpr double kHeaderBytes = 32;  // "t,U2,U3,theta,U,kinetic,elastic\n"

std::string shortNumber(double v) {
    char text[40];
    if (std::abs(v) < 1e12 && v == std::floor(v)) std::snprintf(text, sizeof text, "%.0f", v);
    else std::snprintf(text, sizeof text, "%.3g", v);
    return text;
}

}  // namespace

double sampleBytes(int n, bool keepStates) {
    return static_cast<double>(sizeof(Sample)) + (keepStates ? 12.0 * 8.0 * n : 0.0);
}

RunEstimate estimateRun(const ModelDefinition& model, const SolverOptions& solver, const TimeGrid& time,
                        const PreflightRequest& request) {
    RunEstimate e;
    const double intervals = std::ceil(time.end / time.outputInterval - 1e-9);  // as integrate() counts them
    e.outputRows = solver.method == Method::Static ? 1.0 : intervals + 1.0;  // static: the equilibrium only
    if (!request.csvPath.empty()) e.csvBytes = request.csvCommentBytes + kHeaderBytes + e.outputRows * meanRowBytes(time, intervals);

    switch (stepUse(solver)) {
        case StepUse::FixedExplicit:
        case StepUse::FixedWithinOutput: {
            // whole steps per interval, the last (shorter) interval in as many as it needs
            const double perInterval = std::max(1.0, std::ceil(time.outputInterval / solver.dt - 1e-9));
            e.stepSize = time.outputInterval / perInterval;
            const double lastSpan = time.end - (intervals - 1.0) * time.outputInterval;
            e.steps = (intervals - 1.0) * perInterval + std::max(1.0, std::ceil(lastSpan / e.stepSize - 1e-9));
            break;
        }
        case StepUse::FixedSpanningOutputs:
            e.stepSize = solver.dt >= time.outputInterval
                             ? solver.dt
                             : time.outputInterval / std::ceil(time.outputInterval / solver.dt - 1e-9);
            e.steps = std::ceil(time.end / e.stepSize - 1e-9);
            break;
        case StepUse::Adaptive: break;
    }

    const double n = model.n;
    e.workspaceBytes = kProcessBytes + n * bytesPerRfe(model, solver);
    if (solver.method == Method::Modal) e.workspaceBytes += 2.4 * 8.0 * (6 * n) * (6 * n);  // dense (M, K) modes
    e.keptSampleBytes = e.outputRows * request.bytesPerKeptSample;
    return e;
}

PreflightReport preflight(const ModelDefinition& model, const SolverOptions& solver, const TimeGrid& time,
                          const PreflightRequest& request, const MachineFacts& machine) {
    PreflightReport r;
    const RunEstimate& e = r.estimate = estimateRun(model, solver, time, request);
    const std::string rows = shortNumber(e.outputRows) + " rows (time.end / time.output_dt = " +
                             shortNumber(time.end) + " s / " + shortNumber(time.outputInterval) + " s)";
    if (!request.csvPath.empty()) {
        if (const auto free = machine.freeDiskBytes(request.csvPath); free && e.csvBytes > static_cast<double>(*free))
            r.refusals.push_back({"time.end", "the traces would take " + formatBytes(e.csvBytes) + ", " + rows +
                                                  ", more than the " + formatBytes(static_cast<double>(*free)) +
                                                  " free on the file system of " + request.csvPath +
                                                  ": shorten time.end or lengthen time.output_dt"});
    }
    if (const auto memory = machine.physicalMemoryBytes(); memory && e.memoryBytes() > static_cast<double>(*memory)) {
        const bool samples = e.keptSampleBytes > e.workspaceBytes;
        r.refusals.push_back(
            {samples ? "time.end" : "beam.n",
             "the run would need " + formatBytes(e.memoryBytes()) + " of memory (" + formatBytes(e.workspaceBytes) +
                 " for beam.n = " + shortNumber(model.n) + " with " + methodName(solver.method) + ", " +
                 formatBytes(e.keptSampleBytes) + " for the samples kept), more than the machine's " +
                 formatBytes(static_cast<double>(*memory)) + ": " +
                 (samples ? "shorten time.end or lengthen time.output_dt" : "lower beam.n")});
    }
    if (e.outputRows > kWarnOutputRows)
        r.warnings.push_back({"time.output_dt", "a large output: " + rows + (request.csvPath.empty()
                                                                                  ? std::string()
                                                                                  : ", " + formatBytes(e.csvBytes))});
    const std::string steps = shortNumber(e.steps) + " steps of solver.dt = " + shortNumber(e.stepSize) + " s";
    if (e.steps > static_cast<double>(solver.maxSteps))
        r.warnings.push_back({"solver.max_steps", "the run needs " + steps + ", more than solver.max_steps = " +
                                                      shortNumber(static_cast<double>(solver.maxSteps)) +
                                                      ": it will stop near t = " +
                                                      shortNumber(static_cast<double>(solver.maxSteps) * e.stepSize) +
                                                      " s; raise solver.max_steps or lengthen solver.dt"});
    else if (e.steps > kWarnSteps)
        r.warnings.push_back({"solver.dt", "a long run: " + steps});
    return r;
}

std::string formatBytes(double bytes) {
    static const char* const units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
    int u = 0;
    double v = bytes;
    while (v >= 1000.0 && u < 6) v /= 1000.0, ++u;
    char text[48];
    if (u == 0) std::snprintf(text, sizeof text, "%.0f B", v);
    else std::snprintf(text, sizeof text, "%.3g %s", v, units[u]);
    return text;
}

std::string describeEstimate(const RunEstimate& e, const SolverOptions& solver, const std::string& indent) {
    std::string out = indent + "rows " + shortNumber(e.outputRows);
    if (e.csvBytes > 0.0) out += ", CSV " + shortNumber(std::round(e.csvBytes)) + " B (" + formatBytes(e.csvBytes) + ")";
    out += "\n" + indent;
    if (e.steps > 0.0)
        out += "steps " + shortNumber(e.steps) + " (" + methodName(solver.method) + ", dt = " + shortNumber(e.stepSize) +
               " s)";
    else
        out += "steps not known before the run (" + methodName(solver.method) + " chooses them)";
    out += "\n" + indent + "memory " + shortNumber(std::round(e.memoryBytes())) + " B (" +
           formatBytes(e.memoryBytes()) + ": model, state, Jacobian and factorisations " +
           formatBytes(e.workspaceBytes) + ", kept samples " + formatBytes(e.keptSampleBytes) + ")\n";
    return out;
}

}  // namespace rfem
