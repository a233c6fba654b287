// The profile editor panel: per joint its kind (constant, cycloidal, spin-up, keyframes) and
// parameters; for keyframes the knots are dragged on the ψ(t) plot (double-click adds a knot,
// right-click removes one), with ψ̇ and ψ̈ plotted below. The logic is in profile_editing.*.
#pragma once

#include "rfem/scene.hpp"
#include "view/viewer_state.hpp"

namespace rfem::view {

/// Draws the editor for `scene` into the current window. Returns true if the scene changed
/// (the caller re-submits it, which cancels the running solve).
bool drawProfileEditor(Scene& scene, ProfileEditorState& editor, double cursorTime);

}  // namespace rfem::view
