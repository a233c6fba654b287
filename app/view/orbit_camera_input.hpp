// Mouse → orbit camera: left drag orbits, right or middle drag pans, the wheel zooms.
// Pure math on rfem::render::Camera, so it is unit tested without a window.
#pragma once

#include <Eigen/Core>

#include "render/draw_list.hpp"

namespace rfem::view {

/// The mouse over the 3D view during one frame. The caller fills it only when ImGui does not
/// want the mouse (!io.WantCaptureMouse), so dragging a slider never moves the camera.
struct PointerInput {
    Eigen::Vector2d dragPixels = Eigen::Vector2d::Zero();  ///< Mouse motion this frame [px], y down.
    bool orbiting = false;        ///< Left button held.
    bool panning = false;         ///< Right or middle button held.
    double wheelSteps = 0.0;      ///< Wheel clicks this frame, > 0 away from the user (zoom in).
    double viewportHeight = 1.0;  ///< [px], > 0.
};

/// Tunables of the mapping; the defaults feel like common CAD viewers.
struct OrbitSensitivity {
    double radiansPerPixel = 0.008;
    double zoomPerWheelStep = 0.12;  ///< Distance shrinks by exp(−this) per step.
    double minDistance = 0.05;       ///< [m]
    double maxDistance = 1e4;        ///< [m]
    double maxElevation = 1.55;      ///< [rad], keeps the view from flipping over the pole.
};

/// Unit vectors of the view: right and up on screen, forward into it, in world {0}.
struct CameraBasis {
    Eigen::Vector3d right, up, forward;
};
CameraBasis cameraBasis(const render::Camera& camera);

void orbit(render::Camera& camera, const Eigen::Vector2d& dragPixels, const OrbitSensitivity& s = {});
/// Moves the target so that the point under the cursor follows it (exact at the target's depth).
void pan(render::Camera& camera, const Eigen::Vector2d& dragPixels, double viewportHeight);
void zoom(render::Camera& camera, double wheelSteps, const OrbitSensitivity& s = {});
/// Applies one frame of pointer input.
void applyPointerInput(render::Camera& camera, const PointerInput& input, const OrbitSensitivity& s = {});

}  // namespace rfem::view
