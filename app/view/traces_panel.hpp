// The tip-trace panel: U2, U3, θ and U against t with the shared plot widget (app/plot), a
// cursor at the shown time, a read-out under the mouse, zoom (wheel) and pan (drag) on the
// time axis, and the previous run overlaid in a dimmer colour.
#pragma once

#include "view/viewer_state.hpp"

namespace rfem::view {

/// Draws the panel's contents into the current ImGui window.
void drawTracesPanel(ViewerState& state);

}  // namespace rfem::view
