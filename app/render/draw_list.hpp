// A plain description of what to draw: the renderer draws it, the viewer and the headless
// snapshots build it. No GL here, so tests can inspect it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace rfem::render {

/// A shaded box: pose maps box-local coordinates (centred, axis-aligned) to world {0} [m].
struct Box {
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    Eigen::Vector3d halfExtents = Eigen::Vector3d::Constant(0.05);  ///< [m]
    Eigen::Vector4f color = {0.8f, 0.8f, 0.8f, 1.0f};               ///< RGBA in [0, 1].
};

/// An unlit line segment in world coordinates [m].
struct Line {
    Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
    Eigen::Vector4f color = {1.0f, 1.0f, 1.0f, 1.0f};
};

/// Everything one frame of the 3D view shows.
struct DrawList {
    std::vector<Box> boxes;
    std::vector<Line> lines;
    Eigen::Vector4f background = {0.12f, 0.13f, 0.15f, 1.0f};
};

/// An orbit camera around a target point; z of {0} is up.
struct Camera {
    double azimuth = 0.8;     ///< Around the world z axis [rad].
    double elevation = 0.45;  ///< Above the xy plane [rad], in (−π/2, π/2).
    double distance = 18.0;   ///< From the target [m], > 0.
    Eigen::Vector3d target = Eigen::Vector3d(2.0, 2.0, 0.0);  ///< [m]
    double fovY = 0.8;        ///< Vertical field of view [rad].

    Eigen::Vector3d eye() const;                          ///< Camera position [m].
    Eigen::Matrix4d view() const;                         ///< World → eye.
    Eigen::Matrix4d projection(double aspect) const;      ///< Eye → clip (OpenGL convention).
};

}  // namespace rfem::render
