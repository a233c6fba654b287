// The frame the camera rides in: fixed {0}, the base frame {r} (co-rotating: a link spinning
// with its base stands still on screen, so its deflection can be read), or following the drawn
// tip. A drawing is re-expressed in the chosen frame's coordinates and then seen by the usual
// orbit camera; the framing fits what moves, in that frame. No GL.
#pragma once

#include <string>
#include <vector>

#include "render/camera_framing.hpp"
#include "render/manipulator_draw_list.hpp"

namespace rfem::render {

enum class CameraFrame { Fixed, Base, Tip };

/// "0" (also "fixed"), "r" (also "base"), "tip". Returns "" if valid, else why not.
std::string parseCameraFrame(const std::string& text, CameraFrame& out);
/// The panel's and the caption's name of a frame: "{0} fixed", "{r} co-rotating", "tip".
const char* cameraFrameName(CameraFrame frame);

/// The camera frame's pose in {0} for a drawing: the identity for {0}; for {r} and the tip the
/// axes of {r} turned so that the camera's "up" (its z) is −x_r and the link (z_r) lies along
/// its x, so that the link lies in the picture's horizontal plane; origin at {r}'s origin or at
/// the drawn tip.
Eigen::Matrix4d cameraFrameToWorld(CameraFrame frame, const ManipulatorDrawing& drawing);

/// `list` with every box and line expressed in the coordinates of a frame whose pose in {0}
/// is `frameToWorld`.
DrawList expressedIn(const DrawList& list, const Eigen::Matrix4d& frameToWorld);

/// What the camera fits, in the camera frame's coordinates, over `drawings` (the poses of a
/// run, or the one shown): in {0} the whole manipulator; in {r} the flexible link (and {r}'s
/// origin), which the rigid chain would otherwise dwarf; at the tip a close-up of the link's
/// outer third around the tip.
Bounds framingSubject(CameraFrame frame, const std::vector<ManipulatorDrawing>& drawings);

/// Points of the same subject for frameCamera's tighter fit: the corners of its boxes (of every
/// few RFEs at large n), in the camera frame's coordinates; none for the tip's close-up, whose
/// bounds are its subject.
std::vector<Eigen::Vector3d> framingPoints(CameraFrame frame, const std::vector<ManipulatorDrawing>& drawings);

/// The RFE boxes of a drawing only, for bounds of the link.
Bounds linkBounds(const ManipulatorDrawing& drawing, const Eigen::Matrix4d& worldToFrame = Eigen::Matrix4d::Identity());

/// A grid spacing of 1, 2 or 5 × 10^k [m] giving about `cells` cells over `extent` [m].
double niceGridStep(double extent, int cells = 10);

/// A ground grid under `subject` (frame coordinates): in {0} the plane z = 0, in the moving
/// frames the plane just below the subject; it spans the subject with a margin, its spacing
/// from niceGridStep so that it follows the scene's size.
void addFramedGrid(DrawList& list, CameraFrame frame, const Bounds& subject, const Eigen::Vector4f& color);

}  // namespace rfem::render

namespace rfem::render {

/// A drawn tip at a past time t [s] (drawnTip) in {0}.
struct TipPoint {
    double t = 0.0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

/// The tip's trail as the camera frame shows it, placed in {0} for the base frame {r} now,
/// `baseNow` (so that expressedIn() brings it into the frame with the rest: pass it as
/// ManipulatorStyle::tipTrail): in {0} the path as it was; in {r}
/// and at the tip each past tip relative to {r} at its own time (the link's vibration, not
/// the base's sweep).
std::vector<Eigen::Vector3d> trailInFrame(CameraFrame frame, const Model& model, const std::vector<TipPoint>& tips,
                                          const Eigen::Matrix4d& baseNow);

}  // namespace rfem::render
