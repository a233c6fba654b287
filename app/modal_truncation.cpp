#include "modal_truncation.hpp"

#include "rfem/integrators.hpp"

namespace rfem::app {

ModalTruncation measureModalTruncation(const Model& model, const Scene& scene, const studies::TipSeries& modal) {
    SolverOptions full = scene.solver;
    full.method = Method::Dopri5;  // the modal method's own integrator, on every DOF
    full.fixedStep = false;
    const RunResult r = integrate(model, full, scene.time);
    ModalTruncation out;
    out.fullCpuSeconds = r.stats.cpuSeconds;
    if (r.status != RunStatus::Ok) {
        out.why = "the full model's run " + statusName(r.status) + ": " + r.message;
        return out;
    }
    studies::TipSeries reference;
    for (const Sample& s : r.samples) reference.t.push_back(s.t), reference.tip.push_back(s.tip);
    out.difference = studies::compareTraces(modal, reference);
    out.measured = out.difference.samplesCompared > 0;
    if (!out.measured) out.why = "no output times in common with the full model's run";
    return out;
}

}  // namespace rfem::app
