#include "render/manipulator_draw_list.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "rfem/base_motion.hpp"

namespace rfem::render {
namespace {

Eigen::Matrix4d translationAlongZ(double dz) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m(2, 3) = dz;
    return m;
}

void addAxes(DrawList& list, const Eigen::Matrix4d& frame, double length) {
    const Eigen::Vector3d origin = frame.topRightCorner<3, 1>();
    const Eigen::Vector4f colors[3] = {{0.95f, 0.25f, 0.25f, 1.0f}, {0.3f, 0.9f, 0.3f, 1.0f}, {0.3f, 0.5f, 1.0f, 1.0f}};
    for (int k = 0; k < 3; ++k)
        list.lines.push_back({origin, origin + length * frame.block<3, 1>(0, k), colors[k]});
}

// Radius that every pose of the arm stays within: the sum of the chain's offsets and L.
double reach(const Model& model) {
    double r = model.division().length;
    for (const DhJoint& j : model.definition().base.joints) r += std::abs(j.a) + std::abs(j.d);
    return r + model.definition().base.lastToBase.topRightCorner<3, 1>().norm();
}

void addGrid(DrawList& list, double halfSize, double step, const Eigen::Vector4f& color) {
    const int cells = static_cast<int>(std::ceil(halfSize / step));
    const double h = cells * step;
    for (int k = -cells; k <= cells; ++k) {
        const double c = k * step;
        list.lines.push_back({Eigen::Vector3d(c, -h, 0.0), Eigen::Vector3d(c, h, 0.0), color});
        list.lines.push_back({Eigen::Vector3d(-h, c, 0.0), Eigen::Vector3d(h, c, 0.0), color});
    }
}

}  // namespace

std::vector<double> coordinatesOfState(const Model& model, const std::vector<double>& y) {
    const int n = model.rfeCount();
    if (y.size() != static_cast<size_t>(12 * n))
        throw std::invalid_argument("a state of " + std::to_string(y.size()) + " values for " + std::to_string(n) +
                                    " RFEs; 12 per RFE expected");
    std::vector<double> q(static_cast<size_t>(6 * n));
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < 6; ++k) q[6 * i + k] = y[12 * i + k];
    return q;
}

Eigen::Vector2d sectionHalfExtents(const Segment& segment) {
    // a b×h rectangle has F = bh and J = b h³/12 about its axis, so h = √(12 J/F)
    return {std::sqrt(3.0 * segment.J2 / segment.F), std::sqrt(3.0 * segment.J1 / segment.F)};
}

bool boxBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double halfWidth, Box& out) {
    const Eigen::Vector3d axis = b - a;
    const double length = axis.norm();
    if (length < 1e-9) return false;
    const Eigen::Vector3d z = axis / length;
    // any unit vector across the axis will do for a square section
    const Eigen::Vector3d helper = std::abs(z.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d x = helper.cross(z).normalized();
    out.pose.setIdentity();
    out.pose.block<3, 1>(0, 0) = x;
    out.pose.block<3, 1>(0, 1) = z.cross(x);
    out.pose.block<3, 1>(0, 2) = z;
    out.pose.topRightCorner<3, 1>() = 0.5 * (a + b);
    out.halfExtents = Eigen::Vector3d(halfWidth, halfWidth, 0.5 * length);
    return true;
}

ManipulatorDrawing buildManipulatorDrawing(const Model& model, double t, const double* q,
                                           const ManipulatorStyle& style) {
    ManipulatorDrawing drawing;
    DrawList& list = drawing.list;
    const std::vector<Eigen::Matrix4d> frames = jointFrames(model.definition().base, t);

    // rigid links from {0} through the joint origins to {r}
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    for (const Eigen::Matrix4d& frame : frames) {
        const Eigen::Vector3d origin = frame.topRightCorner<3, 1>();
        Box link;
        link.color = style.rigidLinkColor;
        if (boxBetween(previous, origin, style.rigidLinkHalfWidth, link)) list.boxes.push_back(link);
        previous = origin;
    }
    for (size_t j = 0; j + 1 < frames.size(); ++j) {  // the last frame is {r}, not a joint
        Box joint;
        joint.pose = frames[j];
        joint.halfExtents = Eigen::Vector3d(style.jointHalfSize, style.jointHalfSize, 1.6 * style.jointHalfSize);
        joint.color = style.jointColor;
        list.boxes.push_back(joint);
    }

    const LinkDivision& division = model.division();
    const int n = division.n;
    std::vector<double> magnified(static_cast<size_t>(6 * n), 0.0);
    if (q)
        for (int k = 0; k < 6 * n; ++k) magnified[k] = style.magnify * q[k];
    const std::vector<Segment>& segments = model.definition().segments;

    drawing.firstElementBox = list.boxes.size();
    drawing.elementCount = division.elements.size();
    std::vector<Eigen::Matrix4d> poses;
    for (int i = 0; i <= n; ++i) {
        const RigidElement& element = division.elements[i];
        const double middle = 0.5 * (element.x3begin + element.x3end);
        poses.push_back(model.elementPose(t, i, magnified.data()));
        const Eigen::Vector2d section =
            style.sectionScale * sectionHalfExtents(segments[segmentAt(segments, middle)]);
        Box box;
        // the pose is at the mass centre, which need not be the middle of the element
        box.pose = poses.back() * translationAlongZ(middle - element.x3c);
        box.halfExtents = Eigen::Vector3d(section.x(), section.y(), 0.5 * (element.x3end - element.x3begin));
        box.color = i % 2 == 0 ? style.elementColor : style.elementAltColor;
        list.boxes.push_back(box);
    }

    drawing.firstSpringBox = list.boxes.size();
    if (style.showSprings) {
        for (int i = 1; i <= n; ++i) {
            const SpringDampingElement& sde = division.springs[i - 1];
            const Segment& segment = segments[segmentAt(segments, sde.x3e)];
            Box marker;
            const Eigen::Vector3d eta(sde.etaP[0], sde.etaP[1], sde.etaP[2]);
            marker.pose = poses[i];
            marker.pose.topRightCorner<3, 1>() = (poses[i] * eta.homogeneous()).head<3>();
            marker.halfExtents = Eigen::Vector3d::Constant(1.4 * style.sectionScale * sectionHalfExtents(segment).maxCoeff());
            marker.color = style.springColor;
            list.boxes.push_back(marker);
        }
        drawing.springCount = static_cast<size_t>(n);
    }

    addAxes(list, Eigen::Matrix4d::Identity(), style.frameAxisLength);
    addAxes(list, frames.back(), style.frameAxisLength);
    if (style.gridStep > 0.0) addGrid(list, reach(model), style.gridStep, style.gridColor);
    return drawing;
}

}  // namespace rfem::render
