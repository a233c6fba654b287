// The tip-trace panel: U2, U3, θ and U against t with the shared plot widget (app/plot), a
// cursor at the shown time, a read-out under the mouse, zoom (wheel) and pan (drag) on the
// time axis, and the kept runs overlaid in their colours (run_overlays.hpp), with a table of their peaks.
#pragma once

#include "view/viewer_state.hpp"

namespace rfem::view {

/// Draws the panel's contents into the current ImGui window.
void drawTracesPanel(ViewerState& state);

}  // namespace rfem::view
