// The modal method with the dropped modes held quasi-static (integrator_modal.cpp): on WII it
// stays bounded with few modes (it diverged with 6 and 12 before), within a few % of the full
// model, and its error falls as modes are added.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rfem/integrators.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

// max over the four traces of max over time |X − X_ref| / peak |X_ref|
double relativeError(const RunResult& r, const RunResult& ref) {
    double peak[4] = {0, 0, 0, 0};
    auto values = [](const Sample& s) { return std::array<double, 4>{s.tip.U2, s.tip.U3, s.tip.theta, s.tip.U}; };
    for (const Sample& s : ref.samples)
        for (int k = 0; k < 4; ++k) peak[k] = std::max(peak[k], std::abs(values(s)[k]));
    double worst = 0.0;
    EXPECT_EQ(r.samples.size(), ref.samples.size());
    for (size_t i = 0; i < std::min(r.samples.size(), ref.samples.size()); ++i)
        for (int k = 0; k < 4; ++k)
            worst = std::max(worst, std::abs(values(r.samples[i])[k] - values(ref.samples[i])[k]) / peak[k]);
    return worst;
}

TEST(ModalStiffening, BoundedOnWiiAndConvergingWithTheModes) {
    // the full model: gauss6 at a short step (its error ~1e-8 of the peaks, below any modal one)
    const Scene full = loadScene(test::scenePath("spinup.toml"), {"solver.dt=0.01", "solver.rtol=1e-9", "solver.atol=1e-11"});
    const Model model(full.model);
    const RunResult reference = integrate(model, full.solver, full.time);
    ASSERT_EQ(reference.status, RunStatus::Ok) << reference.message;
    double previous = 1.0;
    for (int modes : {6, 12}) {
        const Scene s = loadScene(test::scenePath("spinup.toml"),
                                  {"solver.method=modal", "solver.modes=" + std::to_string(modes), "solver.rtol=1e-8",
                                   "solver.atol=1e-10"});
        const RunResult r = integrate(model, s.solver, s.time);
        ASSERT_EQ(r.status, RunStatus::Ok) << modes << " modes: " << r.message;
        const double error = relativeError(r, reference);
        EXPECT_LT(error, 0.03) << modes << " modes";  // measured 1.1e-3 (6) and 7.7e-4 (12)
        EXPECT_LT(error, 0.9 * previous) << modes << " modes: the error must fall as modes are added";
        RecordProperty("relative_error_" + std::to_string(modes) + "_modes", std::to_string(error));
        previous = error;
    }
}

}  // namespace
}  // namespace rfem
