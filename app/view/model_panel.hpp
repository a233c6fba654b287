// The model panel: n, variant, method and its tolerances or step, the end time; the model's
// size, highest and lowest natural frequencies and the RK4 stability limit; warnings when the
// chosen variant is out of its range (model_checks.*).
#pragma once

#include "rfem/scene.hpp"
#include "view/viewer_state.hpp"

namespace rfem::view {

/// Draws the panel. Returns true when the scene was changed (an edit was completed).
bool drawModelPanel(Scene& scene, const ResultsView& results, double peakRotationRad);

}  // namespace rfem::view
