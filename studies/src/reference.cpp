#include "rfem/studies/reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rfem/studies/plan.hpp"

namespace rfem::studies {
namespace {

constexpr int kLargestCheckedN = 6;  // dopri5 is stability-limited: its cost grows like n^2

std::string describe(const char* what, const TraceComparison& c) {
    char text[256];
    std::snprintf(text, sizeof text, "%s: |dU2| %.2e m, |dU3| %.2e m, |dtheta| %.2e rad, |dU| %.2e m", what,
                  c.maxAbs[0], c.maxAbs[1], c.maxAbs[2], c.maxAbs[3]);
    return text;
}

double largestDisplacement(const TraceComparison& c) { return std::max({c.maxAbs[0], c.maxAbs[1], c.maxAbs[3]}); }

}  // namespace

void measureErrors(BenchRecord& record, const TipSeries& traces, const TipSeries& reference) {
    if (record.status != BenchStatus::Ok) return;
    const TraceComparison c = compareTraces(traces, reference);
    if (c.samplesCompared == 0 || c.samplesCompared < reference.t.size()) {
        record.status = BenchStatus::Failed;
        record.message = "output times do not match the reference's";
        return;
    }
    record.maxAbsError = c.maxAbs;
    record.maxRelError = c.maxRel;
}

TipSeries richardson(const TipSeries& coarse, const TipSeries& fine) {
    TipSeries out;
    const size_t count = std::min(coarse.t.size(), fine.t.size());
    for (size_t i = 0; i < count; ++i) {
        const TipDisplacement &c = coarse.tip[i], &f = fine.tip[i];
        out.t.push_back(fine.t[i]);
        out.tip.push_back({(4 * f.U2 - c.U2) / 3, (4 * f.U3 - c.U3) / 3, (4 * f.theta - c.theta) / 3,
                           (4 * f.U - c.U) / 3});
    }
    return out;
}

double referenceStep(double outputInterval) { return outputInterval / (2.0 * std::ceil(outputInterval / 2e-4)); }

RunSpec newmarkReference(const RunSpec& base, int n, double dt, double hhtAlpha) {
    char step[64], alpha[64];
    std::snprintf(step, sizeof step, "solver.dt=%.17g", dt);
    std::snprintf(alpha, sizeof alpha, "solver.hht_alpha=%.17g", hhtAlpha);
    std::string setting = "dt=" + shortNumber(dt);
    if (hhtAlpha != 0.0) setting += " hht_alpha=" + shortNumber(hhtAlpha);
    return {base.scene, base.sceneName, {"solver.method=newmark", step, alpha}, n, "newmark", "reference", setting, false};
}

ReferencePlan planReference(const RunSpec& base, int n, double h, std::vector<RunSpec>& specs) {
    ReferencePlan p;
    p.n = n;
    p.coarse = specs.size(), specs.push_back(newmarkReference(base, n, 2 * h));
    p.mid = specs.size(), specs.push_back(newmarkReference(base, n, h));
    p.fine = specs.size(), specs.push_back(newmarkReference(base, n, h / 2));
    if (n <= kLargestCheckedN) {
        p.hasCheck = true, p.check = specs.size();
        specs.push_back({base.scene, base.sceneName,
                         {"solver.method=dopri5", "solver.rtol=1e-11", "solver.atol=1e-13"}, n, "dopri5", "check",
                         "rtol=1e-11", false});
    }
    return p;
}

std::string referenceHeader(double h) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "reference: newmark (average acceleration), Richardson extrapolation of dt = %.4g s and %.4g s\n", h,
                  h / 2);
    return line;
}

Reference evaluateReference(const ReferencePlan& p, const std::vector<RunOutcome>& runs,
                            const std::vector<RunOutcome>& sweep) {
    Reference ref;
    ref.traces = richardson(runs[p.mid].traces, runs[p.fine].traces);
    TraceComparison estimate = compareTraces(richardson(runs[p.coarse].traces, runs[p.mid].traces), ref.traces);
    for (double& e : estimate.maxAbs) e /= 15.0;  // O(h^4): the finer pair is 16x closer
    for (double& e : estimate.maxRel) e /= 15.0;
    ref.displacementError = largestDisplacement(estimate);
    ref.relativeError = *std::max_element(estimate.maxRel.begin(), estimate.maxRel.end());
    char line[400];
    std::snprintf(line, sizeof line, "  n = %-4d %s\n", p.n,
                  describe("error estimate (Richardson 2h,h vs h,h/2, /15)", estimate).c_str());
    ref.report = line;
    if (p.hasCheck) {
        const TraceComparison check = compareTraces(runs[p.check].traces, ref.traces);
        std::snprintf(line, sizeof line, "           %s\n", describe("agreement with dopri5 rtol 1e-11", check).c_str());
        ref.report += line;
        ref.displacementError = std::max(ref.displacementError, largestDisplacement(check));
        ref.relativeError = std::max(ref.relativeError, *std::max_element(check.maxRel.begin(), check.maxRel.end()));
    }
    // runs closer than 100x to the reference are at its floor: their errors are not resolved
    int atFloor = 0, judged = 0;
    for (const RunOutcome& o : sweep)
        if (o.record.n == p.n && o.record.status == BenchStatus::Ok) {
            BenchRecord measured = o.record;
            measureErrors(measured, o.traces, ref.traces);
            if (measured.status != BenchStatus::Ok) continue;
            ++judged;
            if (measured.maxRelativeError() < 100 * ref.relativeError) ++atFloor;
        }
    std::snprintf(line, sizeof line,
                  "           resolves errors above 100x its own, %.1e of the peaks: %d of %d ok runs are below (at "
                  "the floor line of the chart)\n",
                  100 * ref.relativeError, atFloor, judged);
    ref.report += line;
    return ref;
}

}  // namespace rfem::studies
