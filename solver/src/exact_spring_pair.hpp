// The spring wrenches of two SDEs at once, side by side in the lanes of SSE packets, for the
// exact variant's right-hand side: a 3 × 3 rotation's scalar code spends as many instructions
// moving values as computing them, so two SDEs cost little more than one.
#pragma once

#include "exact_sde.hpp"

namespace rfem {

/// exactSdeWrenches of SDE a (between poses la, pa) and SDE b (lb, pb) without dampers on the
/// rotation-vector measure, with the same values to the bit: every lane takes the operations of
/// the one-SDE code in their order. For the usual SDE of a moving link: its l turned (not the
/// clamp, not at rest) and a small relative rotation (|sin θ| < 0.05 and |θ| < 0.05, where the
/// one-SDE code takes its series). Returns false, writing nothing, where a lane is not such.
bool exactSpringWrenchPair(const SpringDampingElement& a, const ElementPose& la, const ElementPose& pa,
                           const SpringDampingElement& b, const ElementPose& lb, const ElementPose& pb,
                           ExactSdeWrenches& wa, ExactSdeWrenches& wb);

}  // namespace rfem
