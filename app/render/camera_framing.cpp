#include "render/camera_framing.hpp"

#include <cmath>
#include <sstream>
#include <vector>

namespace rfem::render {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

struct Preset {
    const char* name;
    double azimuthDeg, elevationDeg;
};
// "top" stops just short of 90° so that the documented open range of Camera::elevation holds.
constexpr Preset kPresets[] = {{"iso", -60.0, 30.0}, {"top", -90.0, 89.9}, {"front", -90.0, 0.0}, {"side", 0.0, 0.0}};

// "1.5,-2,3" → {1.5, −2, 3}; false if any item is not a finite number.
bool parseNumberList(const std::string& text, std::vector<double>& values) {
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        size_t used = 0;
        double v = 0.0;
        try {
            v = std::stod(item, &used);
        } catch (const std::exception&) {
            return false;
        }
        if (used != item.size() || !std::isfinite(v)) return false;
        values.push_back(v);
    }
    return true;
}

}  // namespace

Bounds boxBounds(const DrawList& list) {
    Bounds b;
    for (const Box& box : list.boxes)
        for (int corner = 0; corner < 8; ++corner) {
            const Eigen::Vector3d local((corner & 1 ? 1 : -1) * box.halfExtents.x(),
                                        (corner & 2 ? 1 : -1) * box.halfExtents.y(),
                                        (corner & 4 ? 1 : -1) * box.halfExtents.z());
            b.add((box.pose * local.homogeneous()).head<3>());
        }
    return b;
}

std::string cameraPresetNames() {
    std::string names;
    for (const Preset& p : kPresets) names += (names.empty() ? "" : ", ") + std::string(p.name);
    return names;
}

std::string parseCameraSpec(const std::string& text, CameraSpec& out) {
    for (const Preset& p : kPresets)
        if (text == p.name) {
            out = CameraSpec{p.azimuthDeg * kDegree, p.elevationDeg * kDegree, 0.0};
            return "";
        }
    std::vector<double> values;
    const bool numeric = parseNumberList(text, values);
    const std::string usage = "camera '" + text + "': use a preset (" + cameraPresetNames() +
                              ") or az,el,dist (degrees, degrees, metres; dist 0 frames the manipulator)";
    if (!numeric || values.size() != 3) return usage;
    if (!(std::abs(values[1]) < 90.0)) return usage + "; the elevation must lie strictly between -90 and 90";
    if (values[2] < 0.0) return usage + "; the distance must be >= 0";
    out = CameraSpec{values[0] * kDegree, values[1] * kDegree, values[2]};
    return "";
}

Camera frameCamera(const CameraSpec& spec, const Bounds& subject, double aspect,
                   const std::vector<Eigen::Vector3d>* points) {
    Camera camera;
    camera.azimuth = spec.azimuth;
    camera.elevation = spec.elevation;
    double radius = 1.0;
    if (!subject.empty()) {
        camera.target = 0.5 * (subject.lo + subject.hi);
        radius = std::max(0.5 * (subject.hi - subject.lo).norm(), 0.1);
    }
    if (spec.distance > 0.0) {
        camera.distance = spec.distance;
        return camera;
    }
    // The bounding sphere fits when its tangent cone fits the narrower field of view; that is
    // loose around a long thin arm, so come closer while the bounds' corners stay in the picture.
    const double halfFovX = std::atan(std::tan(0.5 * camera.fovY) * aspect);
    const double sphereDistance = radius / std::sin(std::min(0.5 * camera.fovY, halfFovX));
    const int height = 1000, width = std::max(1, static_cast<int>(std::lround(aspect * height)));
    std::vector<Eigen::Vector3d> corners;
    for (int corner = 0; corner < 8; ++corner)
        corners.emplace_back(corner & 1 ? subject.hi.x() : subject.lo.x(), corner & 2 ? subject.hi.y() : subject.lo.y(),
                             corner & 4 ? subject.hi.z() : subject.lo.z());
    const std::vector<Eigen::Vector3d>& fitted = points && !points->empty() ? *points : corners;
    const auto fits = [&](double distance) {
        Camera c = camera;
        c.distance = distance;
        for (const Eigen::Vector3d& p : fitted) {
            if ((c.view() * p.homogeneous()).z() > -0.1 * distance) return false;  // behind or too near
            const Eigen::Vector3d px = projectToPixel(c, p, width, height);
            if (px.x() < 0.04 * width || px.x() > 0.96 * width || px.y() < 0.06 * height || px.y() > 0.96 * height)
                return false;
        }
        return true;
    };
    double lo = 0.2 * sphereDistance, hi = sphereDistance;
    if (subject.empty() || fits(lo)) hi = lo;
    for (int k = 0; k < 30 && hi - lo > 1e-3 * hi; ++k) (fits(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
    camera.distance = hi;
    return camera;
}

Eigen::Vector3d projectToPixel(const Camera& camera, const Eigen::Vector3d& world, int width, int height) {
    const double aspect = static_cast<double>(width) / height;
    const Eigen::Vector4d clip = camera.projection(aspect) * camera.view() * world.homogeneous();
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    return {0.5 * (ndc.x() + 1.0) * width, 0.5 * (1.0 - ndc.y()) * height, ndc.z()};
}

}  // namespace rfem::render
