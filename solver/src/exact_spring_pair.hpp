// The spring wrenches of two SDEs at once, side by side in the lanes of SSE packets, for the
// exact variant's right-hand side: a 3 × 3 rotation's scalar code spends as many instructions
// moving values as computing them, so two SDEs cost little more than one.
#pragma once

#include "exact_sde.hpp"

namespace rfem {

/// exactSdeWrenches of SDE a (between poses la, pa) and SDE b (lb, pb) without dampers on the
/// rotation-vector measure, with the same values to the bit: every lane takes the operations of
/// the one-SDE code in their order (a relative rotation past the series, |sin θ| or |θ| ≥ 0.05,
/// by the one-SDE code's own functions, lane by lane). For SDEs whose l is turned (not the
/// clamp, not at rest); returns false, writing nothing, where one's is not.
bool exactSpringWrenchPair(const SpringDampingElement& a, const ElementPose& la, const ElementPose& pa,
                           const SpringDampingElement& b, const ElementPose& lb, const ElementPose& pb,
                           ExactSdeWrenches& wa, ExactSdeWrenches& wb);

}  // namespace rfem
