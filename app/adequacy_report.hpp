// The adequacy warnings (rfem/adequacy.hpp) as every command that runs prints them: on stderr,
// "rfem COMMAND: warning: …", after the run when they depend on its rotations.
#pragma once

#include "rfem/model.hpp"
#include "rfem/scene.hpp"

namespace rfem::app {

/// Prints the warnings of `scene` (compiled as `model`) whose run reached element rotations up
/// to `peakRotationRad` [rad]; returns how many.
int printAdequacyWarnings(const char* command, const Scene& scene, const Model& model, double peakRotationRad);

}  // namespace rfem::app
