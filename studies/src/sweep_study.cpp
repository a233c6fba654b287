#include "rfem/studies/sweep_study.hpp"

#include <cstdio>
#include <exception>

namespace rfem::studies {

SweepPointResult runSweepPoint(const std::string& sceneText, const std::string& sceneName,
                               const std::vector<std::string>& overrides, const std::atomic<bool>* cancel,
                               const std::vector<double>& initialState) {
    SweepPointResult r;
    Scene scene;
    try {
        scene = parseScene(sceneText, sceneName, overrides);
    } catch (const std::exception& e) {
        r.status = "invalid";
        r.message = e.what();
        return r;
    }
    SweepMetricsAccumulator metrics(restTime(scene));
    RunControl control;
    control.keepSamples = false;
    control.cancel = cancel;
    control.initialState = initialState;
    control.onSample = [&](const Sample& s) { metrics.add(s); };
    RunResult result;
    try {
        const Model model(scene.model);
        result = integrate(model, scene.solver, scene.time, control);
    } catch (const std::exception& e) {
        r.status = "failed";
        r.message = e.what();
        return r;
    }
    switch (result.status) {
        case RunStatus::Ok: r.status = "ok"; break;
        case RunStatus::Diverged: r.status = "diverged"; break;
        case RunStatus::Failed: r.status = "failed"; break;
        case RunStatus::Cancelled: r.status = "cancelled"; break;
        case RunStatus::Invalid: r.status = "invalid"; break;
    }
    r.message = result.message;
    r.metrics = metrics.result();
    r.steps = result.stats.steps;
    r.cpuSeconds = result.stats.cpuSeconds;
    return r;
}

SweepStudy::SweepStudy(const Scene& scene, std::string sceneName, SweepPlan plan, std::vector<std::string> metrics)
    : sceneText_(sceneToToml(scene)), sceneName_(std::move(sceneName)), plan_(std::move(plan)),
      metrics_(std::move(metrics)) {
    std::uint64_t h = 1469598103934665603ULL;  // FNV-1a 64
    for (const char c : sceneText_) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    digest_ = hex;
}

std::string SweepStudy::preamble() const { return "# rfem sweep: scene digest " + digest_ + "; " + sceneName_; }

std::string SweepStudy::header() const {
    std::vector<std::string> keys;
    for (const SweepAxis& a : plan_.axes) keys.push_back(a.key);
    return sweepCsvHeader(keys, metrics_);
}

std::string SweepStudy::runPoint(size_t point, const std::atomic<bool>* cancel) const {
    return sweepCsvLine(plan_.values(point), runSweepPoint(sceneText_, sceneName_, plan_.overrides(point), cancel),
                        metrics_);
}

}  // namespace rfem::studies
