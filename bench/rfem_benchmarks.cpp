// Timings of the solver's hot paths and of whole runs. Report ratios measured in one run:
// e.g. RHS time per RFE at n = 60 against n = 6000 (the cost must be linear in n).
#include <benchmark/benchmark.h>

#include <complex>
#include <random>

#include "exact_spring_tangent.hpp"
#include "newton_system.hpp"
#include "rfem/integrators.hpp"
#include "rfem/scene.hpp"

namespace {

// sdeRotation: the exact variant's measure of an SDE's rotation (ignored by the others)
rfem::Scene spinupScene(int n, const char* variant = "nonlinear", const char* sdeRotation = "rotation-vector") {
    return rfem::loadScene(std::string(RFEM_SCENES_DIR) + "/spinup.toml",
                           {"beam.n=" + std::to_string(n), std::string("model.variant=") + variant,
                            std::string("model.sde_rotation=") + sdeRotation});
}

std::vector<double> smallState(const rfem::Model& model) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1e-3, 1e-3);
    std::vector<double> y(static_cast<size_t>(model.stateSize()));
    for (double& v : y) v = u(rng);
    return y;
}

// One right-hand side ẏ(t, y) of the nonlinear WII model; items = RFEs, so the report shows
// the time per RFE.
void rightHandSide(benchmark::State& state, const char* variant, const char* sdeRotation) {
    const rfem::Model model(spinupScene(static_cast<int>(state.range(0)), variant, sdeRotation).model);
    const std::vector<double> y = smallState(model);
    std::vector<double> ydot(y.size());
    double t = 6.0;
    for (auto _ : state) {
        model.stateDerivative(t, y.data(), ydot.data());
        benchmark::DoNotOptimize(ydot.data());
        t += 1e-6;
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK_CAPTURE(rightHandSide, nonlinear, "nonlinear", "rotation-vector")->Arg(6)->Arg(60)->Arg(600)->Arg(6000);
BENCHMARK_CAPTURE(rightHandSide, exact, "exact", "rotation-vector")->Arg(6)->Arg(60)->Arg(600)->Arg(6000);
BENCHMARK_CAPTURE(rightHandSide, exact_euler_xyz, "exact", "euler-xyz")->Arg(6)->Arg(60);

// One Jacobian in blocks: analytic (nonlinear, including the tangent of Ω) or by difference
// quotients on three colours of RFEs (exact, 37 right-hand sides).
void jacobian(benchmark::State& state, const char* variant, const char* sdeRotation) {
    const rfem::Model model(spinupScene(static_cast<int>(state.range(0)), variant, sdeRotation).model);
    const std::vector<double> y = smallState(model);
    rfem::BlockJacobian J;
    for (auto _ : state) {
        model.stateJacobian(6.0, y.data(), J);
        benchmark::DoNotOptimize(J.diag.data());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK_CAPTURE(jacobian, nonlinear, "nonlinear", "rotation-vector")->Arg(6)->Arg(60)->Arg(600)->Arg(6000);
BENCHMARK_CAPTURE(jacobian, exact, "exact", "rotation-vector")->Arg(6)->Arg(60)->Arg(600)->Arg(6000);
BENCHMARK_CAPTURE(jacobian, exact_euler_xyz, "exact", "euler-xyz")->Arg(6)->Arg(60);

// The exact variant's turning spring tangent T (exact_spring_tangent.hpp), which the collocation
// methods add to their kept J − T when Newton slows: its cost against one right-hand side.
void springTangent(benchmark::State& state, const char* sdeRotation) {
    const rfem::Model model(spinupScene(static_cast<int>(state.range(0)), "exact", sdeRotation).model);
    const std::vector<double> y = smallState(model);
    rfem::BlockJacobian J;
    model.stateJacobian(6.0, y.data(), J);
    for (auto _ : state) {
        rfem::addExactSpringTangent(model, y.data(), 1.0, J);
        benchmark::DoNotOptimize(J.diag.data());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK_CAPTURE(springTangent, exact, "rotation-vector")->Arg(6)->Arg(60)->Arg(600);
BENCHMARK_CAPTURE(springTangent, exact_euler_xyz, "euler-xyz")->Arg(6)->Arg(60);

// The base pose A0, Ȧ0, Ä0 of the WII manipulator (three DH joints, one moving), which every
// right-hand side evaluates once.
void BM_BasePose(benchmark::State& state) {
    const rfem::Model model(spinupScene(6).model);
    double t = 6.0;
    for (auto _ : state) {
        const rfem::BasePose pose = model.basePose(t);
        benchmark::DoNotOptimize(pose.A0ddot.data());
        t += 1e-6;
    }
}
BENCHMARK(BM_BasePose);

// Output samples: tip displacement and energies at (t, y), once per output interval.
void BM_Energies(benchmark::State& state) {
    const rfem::Model model(spinupScene(6).model);
    const std::vector<double> y = smallState(model);
    double t = 6.0;
    for (auto _ : state) {
        const rfem::Energies e = model.energies(t, y.data());
        benchmark::DoNotOptimize(e.kinetic);
        t += 1e-6;
    }
}
BENCHMARK(BM_Energies);

// A whole WII run, 30 s at n = 6, per method setting.
void runSpinup(benchmark::State& state, const std::vector<std::string>& overrides) {
    const rfem::Scene scene = rfem::loadScene(std::string(RFEM_SCENES_DIR) + "/spinup.toml", overrides);
    const rfem::Model model(scene.model);
    for (auto _ : state) {
        const rfem::RunResult r = rfem::integrate(model, scene.solver, scene.time);
        if (r.status != rfem::RunStatus::Ok) state.SkipWithError(r.message.c_str());
        state.counters["steps"] = static_cast<double>(r.stats.steps);
        state.counters["rhs"] = static_cast<double>(r.stats.rhsEvaluations);
    }
}
// Kane's uniform beam (scenes/uniform_spinup.toml) at n = 60, 30 s, on all coordinates and on
// the planar ones (issue 13: the planar run against the full one, same method).
void runUniformSpinup(benchmark::State& state, const std::vector<std::string>& overrides) {
    std::vector<std::string> all = {"beam.n=60"};
    all.insert(all.end(), overrides.begin(), overrides.end());
    const rfem::Scene scene = rfem::loadScene(std::string(RFEM_SCENES_DIR) + "/uniform_spinup.toml", all);
    const rfem::Model model(scene.model);
    for (auto _ : state) {
        const rfem::RunResult r = rfem::integrate(model, scene.solver, scene.time);
        if (r.status != rfem::RunStatus::Ok) state.SkipWithError(r.message.c_str());
        state.counters["rhs"] = static_cast<double>(r.stats.rhsEvaluations);
    }
}
BENCHMARK_CAPTURE(runUniformSpinup, gauss6_full, {"model.coordinates=full"})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runUniformSpinup, gauss6_planar, {"model.coordinates=planar"})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runUniformSpinup, radau5_full, {"model.coordinates=full", "solver.method=radau5"})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runUniformSpinup, radau5_planar, {"model.coordinates=planar", "solver.method=radau5"})->Unit(benchmark::kMillisecond);
// the exact variant, planar (planar_exact.cpp) against full, the scene's gauss6
BENCHMARK_CAPTURE(runUniformSpinup, exact_gauss6_full, {"model.coordinates=full", "model.variant=exact"})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runUniformSpinup, exact_gauss6_planar, {"model.coordinates=planar", "model.variant=exact"})->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(runSpinup, rk4_dt3e-4, {"solver.method=rk4", "solver.dt=3e-4"})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runSpinup, bdf2_rtol1e-7, {"solver.method=cvode-bdf", "solver.max_order=2", "solver.rtol=1e-7", "solver.atol=1e-7"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runSpinup, bdf5_rtol1e-6, {"solver.method=cvode-bdf", "solver.rtol=1e-6", "solver.atol=1e-8"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runSpinup, newmark_dt1e-3, {"solver.method=newmark", "solver.dt=1e-3"})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runSpinup, newmark_dt5e-4, {"solver.method=newmark", "solver.dt=5e-4"})->Unit(benchmark::kMillisecond);
// the speed target of issue 3 (max tip error ≤ 1e-5 m): gauss6 at 40 ms steps; and radau5 alike
BENCHMARK_CAPTURE(runSpinup, gauss6_dt0.04, {"solver.method=gauss6", "solver.dt=0.04", "solver.rtol=1e-5", "solver.atol=1e-7"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runSpinup, radau5_dt0.04, {"solver.method=radau5", "solver.dt=0.04", "solver.rtol=1e-5", "solver.atol=1e-7"})
    ->Unit(benchmark::kMillisecond);
// the scene as it is (its default method), for the paper's model and the exact one
BENCHMARK_CAPTURE(runSpinup, scene_nonlinear, {"model.variant=nonlinear"})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runSpinup, newmark_exact, {"model.variant=exact", "solver.method=newmark", "solver.dt=5e-4"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runSpinup, radau5_exact_euler_xyz, {"model.variant=exact", "model.sde_rotation=euler-xyz", "solver.method=radau5", "solver.dt=0.025", "solver.rtol=1e-7", "solver.atol=1e-9"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runSpinup, radau5_exact, {"model.variant=exact", "solver.method=radau5", "solver.dt=0.025", "solver.rtol=1e-7", "solver.atol=1e-9"})
    ->Unit(benchmark::kMillisecond);
// the fastest exact setting within 1e-5 m of a tight exact run (issue 14's target, README: dt
// 90 ms with Newton stopped at rtol 2e-3, U2 within 4.9e-6 m; at the scene's rtol 1e-5, 8.3e-6 m),
// one with half the criterion to spare (dt 80 ms, 5.3e-6 m), the previous round's (dt 50 ms), and
// gauss6 at the scene's own settings
BENCHMARK_CAPTURE(runSpinup, radau5_exact_dt0.09_newton2e-3,
                  {"model.variant=exact", "solver.method=radau5", "solver.dt=0.09", "solver.rtol=2e-3", "solver.atol=2e-5"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runSpinup, radau5_exact_dt0.09, {"model.variant=exact", "solver.method=radau5", "solver.dt=0.09"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runSpinup, radau5_exact_dt0.08, {"model.variant=exact", "solver.method=radau5", "solver.dt=0.08"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runSpinup, radau5_exact_dt0.05, {"model.variant=exact", "solver.method=radau5", "solver.dt=0.05"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runSpinup, scene_exact, {"model.variant=exact"})->Unit(benchmark::kMillisecond);
// n = 60, the paper's model and the exact one at the scene's settings and with radau5
BENCHMARK_CAPTURE(runSpinup, scene_nonlinear_n60, {"beam.n=60"})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runSpinup, scene_exact_n60, {"beam.n=60", "model.variant=exact"})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runSpinup, radau5_nonlinear_n60, {"beam.n=60", "solver.method=radau5"})->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runSpinup, radau5_exact_n60, {"beam.n=60", "model.variant=exact", "solver.method=radau5"})
    ->Unit(benchmark::kMillisecond);

// One simplified-Newton solve of the three-stage collocation methods at n RFEs: the real
// system S(h/γ) and the complex one S(h/μ) on the 6n velocity unknowns (gauss6 at dt 40 ms).
void BM_CollocationSolves(benchmark::State& state) {
    const rfem::Model model(spinupScene(static_cast<int>(state.range(0))).model);
    const std::vector<double> y = smallState(model);
    rfem::BlockJacobian J;
    model.stateJacobian(6.0, y.data(), J);
    const double h = 0.04, gamma = 4.6443707092521, alpha = 3.6778146453739, beta = 3.5087619195674;  // of A⁻¹
    const std::complex<double> c = h / std::complex<double>(alpha, -beta);
    rfem::NewtonSystem real;
    rfem::ComplexNewtonSystem complex;
    real.factor(J, h / gamma, (h / gamma) * (h / gamma));
    complex.factor(J, c, c * c);
    std::vector<double> a(static_cast<size_t>(model.dofs()), 1e-3), b(a), d(a);
    for (auto _ : state) {
        real.solveReduced(a.data());
        complex.solveReduced(b.data(), d.data());
        benchmark::DoNotOptimize(a.data());
        benchmark::DoNotOptimize(d.data());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_CollocationSolves)->Arg(6)->Arg(60)->Arg(600);

// The factorisations behind those solves, for the paper's model and the exact one (whose
// collocation steps refactor whenever the turning tangent is added): the real S(h/γ) and the
// complex S(h/μ), the latter on split real and imaginary parts (split_complex_block_lu.hpp).
void collocationFactors(benchmark::State& state, const char* variant) {
    const rfem::Model model(spinupScene(static_cast<int>(state.range(0)), variant).model);
    const std::vector<double> y = smallState(model);
    rfem::BlockJacobian J;
    model.stateJacobian(6.0, y.data(), J);
    const double h = 0.05, gamma = 3.6378342527444, alpha = 2.6810828736277, beta = 3.0504301992474;  // radau5's A⁻¹
    const std::complex<double> c = h / std::complex<double>(alpha, -beta);
    rfem::NewtonSystem real;
    rfem::ComplexNewtonSystem complex;
    for (auto _ : state) {
        real.factor(J, h / gamma, (h / gamma) * (h / gamma));
        complex.factor(J, c, c * c);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK_CAPTURE(collocationFactors, nonlinear, "nonlinear")->Arg(6)->Arg(60)->Arg(600);
BENCHMARK_CAPTURE(collocationFactors, exact, "exact")->Arg(6)->Arg(60);

}  // namespace

BENCHMARK_MAIN();
