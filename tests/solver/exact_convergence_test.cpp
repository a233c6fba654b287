// Convergence in n of the exact variant on WII (a long test: ctest label "long", ~5 s), and the
// largest radau5 step that keeps it within 1e-5 m of a tight run.
// The rotation-vector measure is second order in every trace; the euler-xyz measure converges
// to the same limit, at first order in the traces twist couples into (U3, θ).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>

#include "rfem/integrators.hpp"
#include "rfem/scene.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

using Traces = std::array<std::vector<double>, 4>;  // U2, U3, θ, U

// WII to the end of the spin-up (15 s), radau5 on steps of 10 ms with a tight Newton: its time
// error (< 1e-8 of the peaks) is far below the differences in n compared here
Traces spinUp(int n, SdeRotation measure) {
    Scene scene = loadScene(test::scenePath("spinup.toml"),
                            {"model.variant=\"exact\"", "beam.n=" + std::to_string(n), "solver.method=\"radau5\"",
                             "solver.dt=0.01", "solver.rtol=1e-10", "solver.atol=1e-12", "time.end=15.0",
                             "time.output_dt=0.05"});
    scene.model.sdeRotation = measure;
    const RunResult r = integrate(Model(scene.model), scene.solver, scene.time);
    EXPECT_EQ(r.status, RunStatus::Ok) << r.message;
    Traces traces;
    for (const Sample& s : r.samples) {
        traces[0].push_back(s.tip.U2);
        traces[1].push_back(s.tip.U3);
        traces[2].push_back(s.tip.theta);
        traces[3].push_back(s.tip.U);
    }
    return traces;
}

// max over time of |a − b| relative to the peak of b, per trace
std::array<double, 4> difference(const Traces& a, const Traces& b) {
    std::array<double, 4> d{};
    for (int k = 0; k < 4; ++k) {
        double worst = 0.0, peak = 0.0;
        for (size_t i = 0; i < b[k].size() && i < a[k].size(); ++i) {
            worst = std::max(worst, std::abs(a[k][i] - b[k][i]));
            peak = std::max(peak, std::abs(b[k][i]));
        }
        d[k] = worst / peak;
    }
    return d;
}

const char* const kTrace[4] = {"U2", "U3", "theta", "U"};
const int kRfes[4] = {12, 24, 48, 96};

TEST(LongExactConvergence, RotationVectorMeasureIsSecondOrderInNOnEveryTraceOfWII) {
    std::map<int, Traces> run;
    for (int n : kRfes) run[n] = spinUp(n, SdeRotation::RotationVector);
    std::array<double, 4> coarse = difference(run[12], run[24]);
    for (int k = 1; k + 1 < 4; ++k) {
        const std::array<double, 4> fine = difference(run[kRfes[k]], run[kRfes[k + 1]]);
        for (int j = 0; j < 4; ++j) {
            const double order = std::log2(coarse[j] / fine[j]);
            std::printf("%-5s n = %d/%d/%d: differences %.3e, %.3e, observed order %.2f\n", kTrace[j], kRfes[k - 1],
                        kRfes[k], kRfes[k + 1], coarse[j], fine[j], order);
            EXPECT_GE(order, 1.8) << kTrace[j] << " at n = " << kRfes[k];  // measured 1.97–2.00
        }
        coarse = fine;
    }
}

TEST(LongExactConvergence, BothMeasuresHaveTheSameLimitEulerAnglesAtFirstOrder) {
    std::array<double, 4> previous{};
    for (int n : kRfes) {
        const std::array<double, 4> d =
            difference(spinUp(n, SdeRotation::EulerXyz), spinUp(n, SdeRotation::RotationVector));
        for (int j = 0; j < 4; ++j) {
            std::printf("%-5s n = %d: euler-xyz against rotation-vector %.3e of the peak\n", kTrace[j], n, d[j]);
            // the difference is euler-xyz's O(1/n) error: it halves as n doubles
            if (n > kRfes[0]) {
                EXPECT_GT(previous[j] / d[j], 1.8) << kTrace[j] << " at n = " << n;
                EXPECT_LT(previous[j] / d[j], 2.2) << kTrace[j] << " at n = " << n;
            }
        }
        previous = d;
    }
    EXPECT_LT(previous[1], 0.02);  // U3 at n = 96: measured 1.0e-2
}

// The step of the README's speed table (issue 14) and of spinup.toml's comment: exact radau5 at
// dt 90 ms, the scene's tolerances, keeps U2, U3 and U within 1e-5 m of a tight exact run over
// the whole 30 s (measured 8.3e-6 m in U2), where dt 100 ms does not (1.35e-5 m), and so do
// looser Newton tolerances at that step; the scene's
// gauss6 at dt 50 ms stays within 2e-6 m.
TEST(LongExactStep, Radau5At90MsStaysWithinTenMicronsOfATightRun) {
    const auto run = [](const std::vector<std::string>& settings) {
        std::vector<std::string> overrides{"model.variant=\"exact\"", "solver.method=\"radau5\""};
        overrides.insert(overrides.end(), settings.begin(), settings.end());
        const Scene scene = loadScene(test::scenePath("spinup.toml"), overrides);
        const RunResult r = integrate(Model(scene.model), scene.solver, scene.time);
        EXPECT_EQ(r.status, RunStatus::Ok) << r.message;
        return r;
    };
    const RunResult tight = run({"solver.dt=0.0025", "solver.rtol=1e-11", "solver.atol=1e-13"});
    const auto tipError = [&](const RunResult& r) {
        EXPECT_EQ(r.samples.size(), tight.samples.size());
        double worst = 0.0;
        for (size_t k = 0; k < std::min(r.samples.size(), tight.samples.size()); ++k) {
            const TipDisplacement &a = r.samples[k].tip, &b = tight.samples[k].tip;
            worst = std::max({worst, std::abs(a.U2 - b.U2), std::abs(a.U3 - b.U3), std::abs(a.U - b.U)});
        }
        return worst;
    };
    const double at90 = tipError(run({"solver.dt=0.09"})), at100 = tipError(run({"solver.dt=0.1"}));
    std::printf("exact radau5: max tip error %.3e m at dt 90 ms, %.3e m at dt 100 ms\n", at90, at100);
    EXPECT_LT(at90, 1e-5);
    EXPECT_GT(at100, 1e-5);
    // the README's fastest exact run of WII within 1e-5 m: the same step with Newton stopped at
    // rtol 2e-3, atol 2e-5 (at 90 ms the step's truncation error, not the iteration's, is what is
    // left; measured 4.9e-6 m)
    const double loose = tipError(run({"solver.dt=0.09", "solver.rtol=2e-3", "solver.atol=2e-5"}));
    std::printf("exact radau5 at dt 90 ms, Newton rtol 2e-3, atol 2e-5: max tip error %.3e m\n", loose);
    EXPECT_LT(loose, 1e-5);
    // and the scene's own gauss6 at dt 50 ms, whose stage predictor lets Newton stop at its
    // tolerance (README: 6.5e-7 m in U2 and 1.9e-5 rad in θ, from 1.8e-7 m and 6.9e-6 rad)
    const RunResult gauss6 = run({"solver.method=\"gauss6\"", "solver.dt=0.05"});
    double theta = 0.0;
    for (size_t k = 0; k < std::min(gauss6.samples.size(), tight.samples.size()); ++k)
        theta = std::max(theta, std::abs(gauss6.samples[k].tip.theta - tight.samples[k].tip.theta));
    std::printf("exact gauss6 at dt 50 ms: max tip error %.3e m, theta %.3e rad\n", tipError(gauss6), theta);
    EXPECT_LT(tipError(gauss6), 2e-6);
    EXPECT_LT(theta, 5e-5);
}

}  // namespace
}  // namespace rfem
