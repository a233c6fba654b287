// What the model panel shows about a scene besides its settings: size, frequencies, the RK4
// step limit, and warnings when the chosen variant is out of its range. The estimates are the
// solver's (rfem/adequacy.hpp), which `rfem run`, `snapshot` and `bench` print too.
#pragma once

#include <string>
#include <vector>

#include "rfem/adequacy.hpp"
#include "rfem/model.hpp"
#include "rfem/scene.hpp"
#include "view/view_sample.hpp"

namespace rfem::view {

using rfem::computeModelFigures;
using rfem::kSmallAngleLimit;
using rfem::ModelFigures;

/// Largest |φ| of any RFE over the samples (bending and twist rotations) [rad].
double peakRotation(const std::vector<SharedSample>& samples);

/// The adequacy warnings of rfem/adequacy.hpp, for the panel.
inline std::vector<std::string> modelWarnings(const Scene& scene, const ModelFigures& figures, double peakRotationRad) {
    return adequacyWarnings(scene, figures, peakRotationRad);
}

}  // namespace rfem::view
