// The adequacy warnings (rfem/adequacy.hpp) as every command that runs prints them: on stderr,
// "rfem COMMAND: warning: …", after the run when they depend on its rotations.
#pragma once

#include "rfem/model.hpp"
#include "rfem/scene.hpp"

namespace rfem::app {

/// Prints the warnings of `scene` (compiled as `model`) whose run reached element rotations up
/// to `peakRotationRad` [rad] and found `omegaMax` [rad/s] (0: not computed; not computed here
/// either). Returns how many.
int printAdequacyWarnings(const char* command, const Scene& scene, const Model& model, double peakRotationRad,
                          double omegaMax = 0.0);

}  // namespace rfem::app
