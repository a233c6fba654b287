// Choosing a camera: named presets or explicit angles, framed on what is drawn; and the
// projection of a world point to image pixels (for tests and overlays). No GL.
#pragma once

#include <string>
#include <vector>

#include "render/draw_list.hpp"

namespace rfem::render {

/// Axis-aligned bounds in world coordinates [m].
struct Bounds {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
    bool empty() const { return lo.x() > hi.x(); }
    void add(const Eigen::Vector3d& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
    void add(const Bounds& b) {
        if (!b.empty()) add(b.lo), add(b.hi);
    }
};

/// Bounds of the boxes' corners (lines such as the ground grid are context, not subject).
Bounds boxBounds(const DrawList& list);

/// Where the camera looks from: angles in radians; distance 0 means "fit the subject".
struct CameraSpec {
    double azimuth = -1.0471975511965976;  ///< iso: −60°.
    double elevation = 0.5235987755982988;  ///< iso: 30°.
    double distance = 0.0;                   ///< [m]; 0: framed to the bounds.
};

/// Parses "iso", "top", "front" (from −y), "side" (from +x), or "az,el,dist" with az and el
/// in degrees and dist in metres (dist 0: fit). Returns an empty string if valid, else why not.
std::string parseCameraSpec(const std::string& text, CameraSpec& out);

/// Names of the presets, for help texts: "iso, top, front, side".
std::string cameraPresetNames();

/// A camera looking at the centre of `subject` from `spec`, at spec.distance or, if 0, at the
/// distance where the subject's bounding sphere fills the view of the given aspect (w/h).
/// With `points` (e.g. the corners of the boxes the subject is made of), the distance is the
/// nearest at which those points, rather than the bounds' corners, stay in the picture: a
/// tighter fit around a link swept through a disk.
Camera frameCamera(const CameraSpec& spec, const Bounds& subject, double aspect,
                   const std::vector<Eigen::Vector3d>* points = nullptr);

/// Pixel coordinates (x right, y down from the top-left corner, pixel centres at +0.5) of a
/// world point in a width×height image; z of the result is the NDC depth in [−1, 1].
Eigen::Vector3d projectToPixel(const Camera& camera, const Eigen::Vector3d& world, int width, int height);

}  // namespace rfem::render
