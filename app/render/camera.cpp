// The orbit camera of draw_list.hpp: eye on a sphere around the target, z up.
#include <algorithm>
#include <cmath>

#include "render/draw_list.hpp"

namespace rfem::render {
namespace {

// Unit vector from the target to the eye.
Eigen::Vector3d backward(const Camera& c) {
    return {std::cos(c.elevation) * std::cos(c.azimuth), std::cos(c.elevation) * std::sin(c.azimuth),
            std::sin(c.elevation)};
}

}  // namespace

Eigen::Vector3d Camera::eye() const { return target + distance * backward(*this); }

Eigen::Matrix4d Camera::view() const {
    const Eigen::Vector3d back = backward(*this);
    // the derivative of `back` along the elevation: the screen's up, never parallel to `back`,
    // so even a view straight from above stays defined
    const Eigen::Vector3d up(-std::sin(elevation) * std::cos(azimuth), -std::sin(elevation) * std::sin(azimuth),
                             std::cos(elevation));
    const Eigen::Vector3d right = up.cross(back);
    Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
    v.block<1, 3>(0, 0) = right.transpose();
    v.block<1, 3>(1, 0) = up.transpose();
    v.block<1, 3>(2, 0) = back.transpose();
    const Eigen::Vector3d e = eye();
    v(0, 3) = -right.dot(e);
    v(1, 3) = -up.dot(e);
    v(2, 3) = -back.dot(e);
    return v;
}

Eigen::Matrix4d Camera::projection(double aspect) const {
    // near and far follow the distance so that depth precision suits any zoom
    const double nearPlane = std::max(1e-3, 0.02 * distance), farPlane = 50.0 * distance + 100.0;
    const double f = 1.0 / std::tan(0.5 * fovY);
    Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
    p(0, 0) = f / aspect;
    p(1, 1) = f;
    p(2, 2) = (farPlane + nearPlane) / (nearPlane - farPlane);
    p(2, 3) = 2.0 * farPlane * nearPlane / (nearPlane - farPlane);
    p(3, 2) = -1.0;
    return p;
}

}  // namespace rfem::render
