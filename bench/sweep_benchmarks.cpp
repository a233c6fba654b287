// What a point of `rfem sweep` costs beyond its run: the spin-up integrated bare (the samples
// streamed to nothing) against SweepStudy::runPoint of the same point (its scene read from
// text with the point's overrides, the metrics gathered, the CSV row formatted).
#include <benchmark/benchmark.h>

#include "rfem/scene.hpp"
#include "rfem/studies/sweep_study.hpp"

namespace {

const char* kRate = "base.joints[1].profile.rate=5", *kDuration = "base.joints[1].profile.duration=12";

void BM_SpinupIntegrateBare(benchmark::State& state) {
    const rfem::Scene scene = rfem::loadScene(RFEM_SCENES_DIR "/spinup.toml", {kRate, kDuration});
    const rfem::Model model(scene.model);
    rfem::RunControl control;
    control.keepSamples = false;
    control.onSample = [](const rfem::Sample& s) { benchmark::DoNotOptimize(s.t); };
    for (auto _ : state) benchmark::DoNotOptimize(rfem::integrate(model, scene.solver, scene.time, control).stats.steps);
}
BENCHMARK(BM_SpinupIntegrateBare)->Unit(benchmark::kMillisecond);

void BM_SpinupSweepPoint(benchmark::State& state) {
    const rfem::Scene scene = rfem::loadScene(RFEM_SCENES_DIR "/spinup.toml");
    const rfem::studies::SweepStudy study(
        scene, "spinup.toml", rfem::studies::makeSweepPlan({"base.joints[1].profile.rate=[5]", "base.joints[1].profile.duration=[12]"}, false),
        rfem::studies::sweepMetricNames());
    for (auto _ : state) benchmark::DoNotOptimize(study.runPoint(0));
}
BENCHMARK(BM_SpinupSweepPoint)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
