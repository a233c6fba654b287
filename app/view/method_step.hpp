// The step dt a method gets when the model panel switches to it: the scenes' dt is chosen for
// their own method, and e.g. gauss6's 40 ms steps are far out of range for newmark or rk4.
#pragma once

#include <string>

#include "rfem/scene.hpp"
#include "view/model_checks.hpp"

namespace rfem::view {

/// Steps [s] the panel proposes: Newmark's as in the scenes (measured: traces within ~1e-6 of
/// their peaks), a fraction of the explicit stability limit, and for gauss6 and radau5 a
/// fraction of the first natural period (~30 steps per period: 2e-7 m on WII).
constexpr double kNewmarkStep = 5e-4;
constexpr double kExplicitStepFraction = 0.9;
constexpr double kCollocationStepsPerPeriod = 30.0;
constexpr double kCollocationFallbackStep = 0.02;  // when the first frequency is not known

/// solver.dt [s] for `scene` after its method changed from `previousMethod` to
/// scene.solver.method: the current dt where it is valid for the new method (within one output
/// interval for rk4, newmark and fixed-step dopri5; below the stability limit for the explicit
/// ones), else one that suits it. Switching to gauss6 or radau5 from a method with short steps
/// proposes their long step, their reason to be chosen.
double stepForMethod(const Scene& scene, const std::string& previousMethod, const ModelFigures& figures);

}  // namespace rfem::view
