#include "unit_quaternion.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace rfem {
namespace {

constexpr double kSeriesBelow = 0.05;  // as rotation_vector.cpp: |φ| for the maps, |v| for the log

}  // namespace

QuaternionAndRate quaternionAndRate(const Eigen::Vector3d& phi, const Eigen::Vector3d& phidot) {
    // sin(θ/2)/θ, cos(θ/2) and J's a = (1 − cos θ)/θ², b = (θ − sin θ)/θ³ of θ = |φ|; their series
    // below 0.05 (truncation below 1e-16 there)
    const double t2 = phi.squaredNorm(), theta = std::sqrt(t2);
    double halfSinc = 0.5 - t2 / 48.0 + t2 * t2 / 3840.0 - t2 * t2 * t2 / 645120.0;
    double ch = 1.0 - t2 / 8.0 + t2 * t2 / 384.0 - t2 * t2 * t2 / 46080.0;
    double a = 0.5 - t2 / 24.0 + t2 * t2 / 720.0 - t2 * t2 * t2 / 40320.0;
    double b = 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0 - t2 * t2 * t2 / 362880.0;
    if (theta >= kSeriesBelow) {
        const double sh = std::sin(0.5 * theta);
        ch = std::cos(0.5 * theta);
        halfSinc = sh / theta;
        a = 2.0 * sh * sh / t2;
        b = (theta - 2.0 * sh * ch) / (t2 * theta);
    }
    const Eigen::Vector3d c = phi.cross(phidot);
    return {{ch, halfSinc * phi}, phidot - a * c + b * phi.cross(c)};
}

Eigen::Vector3d vectorOfQuaternion(const UnitQuaternion& q) {
    // |v| = sin(|θ|/2), w = cos(|θ|/2) for w ≥ 0; θ = 2 asin|v| v/|v|
    const double sign = q.w < 0.0 ? -1.0 : 1.0, w = sign * q.w;
    const double x2 = q.v.squaredNorm(), x = std::sqrt(x2);
    double factor;
    if (x < kSeriesBelow && w > 0.0)
        factor = 2.0 * (1.0 + x2 * (1.0 / 6.0 + x2 * (3.0 / 40.0 + x2 * (5.0 / 112.0 + x2 * (35.0 / 1152.0 + x2 * (63.0 / 2816.0))))));
    else
        factor = 2.0 * std::atan2(x, w) / x;
    return (sign * factor) * q.v;
}

}  // namespace rfem
