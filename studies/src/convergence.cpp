#include "rfem/studies/convergence.hpp"

#include <algorithm>
#include <cstdio>

#include "rfem/studies/reference.hpp"

namespace rfem::studies {

RunSpec convergenceRun(const RunSpec& base, int largestN, double h) {
    // HHT damping: average acceleration's Newton iteration fails on the spin-up at n = 48; the
    // small O(dt^2) error it adds is far below the discretisation errors this run judges
    return newmarkReference(base, 2 * largestN, h, -0.05);
}

ConvergenceStudy convergenceStudy(const std::vector<int>& ns, const std::vector<TipSeries>& references,
                                  const RunOutcome& finest, double h) {
    ConvergenceStudy study;
    const bool finestOk = finest.record.status == BenchStatus::Ok;
    const TipSeries& against = finestOk ? finest.traces : references.back();
    study.referenceN = finestOk ? finest.record.n : ns.back();
    if (!finestOk)
        study.note = "the run at n = " + std::to_string(finest.record.n) + " for the convergence chart " +
                     benchStatusName(finest.record.status) + " (" + finest.record.message + "); compared against n = " +
                     std::to_string(study.referenceN) + " instead\n";
    for (size_t k = 0; k < ns.size(); ++k)
        if (ns[k] != study.referenceN) study.points.push_back({ns[k], compareTraces(references[k], against).maxRel});
    char text[200];
    if (finestOk)
        std::snprintf(text, sizeof text,
                      "Discretisation error vs n: each n's reference against n = %d (newmark HHT a=-0.05, dt=%.3g s)",
                      study.referenceN, h);
    else
        std::snprintf(text, sizeof text,
                      "Discretisation error vs n: each n's reference against the reference at n = %d", study.referenceN);
    study.title = text;
    return study;
}

std::string convergenceSummary(const ConvergenceStudy& study) {
    char text[120];
    std::snprintf(text, sizeof text, "discretisation error (max over traces, relative) against n = %d:", study.referenceN);
    std::string out = text;
    for (const ConvergencePoint& p : study.points) {
        std::snprintf(text, sizeof text, "  n = %d: %.2e", p.n, *std::max_element(p.maxRel.begin(), p.maxRel.end()));
        out += text;
    }
    return out;
}

}  // namespace rfem::studies
