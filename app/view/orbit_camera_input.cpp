#include "view/orbit_camera_input.hpp"

#include <algorithm>
#include <cmath>

namespace rfem::view {

CameraBasis cameraBasis(const render::Camera& c) {
    const double ca = std::cos(c.azimuth), sa = std::sin(c.azimuth);
    const double ce = std::cos(c.elevation), se = std::sin(c.elevation);
    // the eye sits at target + distance·(ce·ca, ce·sa, se); z of {0} is up
    CameraBasis b;
    b.forward = -Eigen::Vector3d(ce * ca, ce * sa, se);
    b.right = Eigen::Vector3d(-sa, ca, 0.0);
    b.up = Eigen::Vector3d(-se * ca, -se * sa, ce);
    return b;
}

void orbit(render::Camera& camera, const Eigen::Vector2d& drag, const OrbitSensitivity& s) {
    // dragging right turns the scene right, i.e. the eye moves left around the target
    camera.azimuth = std::remainder(camera.azimuth - s.radiansPerPixel * drag.x(), 2.0 * M_PI);
    camera.elevation = std::clamp(camera.elevation + s.radiansPerPixel * drag.y(), -s.maxElevation,
                                  s.maxElevation);
}

void pan(render::Camera& camera, const Eigen::Vector2d& drag, double viewportHeight) {
    if (!(viewportHeight > 0.0)) return;
    const double metresPerPixel = 2.0 * camera.distance * std::tan(0.5 * camera.fovY) / viewportHeight;
    const CameraBasis b = cameraBasis(camera);
    // the scene follows the cursor: the target moves against the drag
    camera.target += metresPerPixel * (-drag.x() * b.right + drag.y() * b.up);
}

void zoom(render::Camera& camera, double wheelSteps, const OrbitSensitivity& s) {
    camera.distance =
        std::clamp(camera.distance * std::exp(-s.zoomPerWheelStep * wheelSteps), s.minDistance, s.maxDistance);
}

void applyPointerInput(render::Camera& camera, const PointerInput& input, const OrbitSensitivity& s) {
    if (input.orbiting) orbit(camera, input.dragPixels, s);
    else if (input.panning) pan(camera, input.dragPixels, input.viewportHeight);
    if (input.wheelSteps != 0.0) zoom(camera, input.wheelSteps, s);
}

}  // namespace rfem::view
