#include "render/manipulator_draw_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/link_fields.hpp"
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

Eigen::Vector3d drawnTip(const Model& model, double t, const double* q, double magnify) {
    const int n = model.rfeCount();
    std::vector<double> magnified(static_cast<size_t>(6 * n), 0.0);
    if (q)
        for (int k = 0; k < 6 * n; ++k) magnified[static_cast<size_t>(k)] = magnify * q[k];
    const RigidElement& last = model.division().elements.back();
    return (model.elementPose(t, n, magnified.data()) * Eigen::Vector4d(0.0, 0.0, last.x3end - last.x3c, 1.0)).head<3>();
}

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
    // the fixed sizes suit a reach of 12 m (the paper's arms); other arms scale them, so that a
    // 0.5 m link is not hidden in its joints nor an 80 m one drawn with specks
    const double size = reach(model) / 12.0;
    const std::vector<Eigen::Matrix4d> frames = jointFrames(model.definition().base, t);

    // rigid links from {0} through the joint origins to {r}
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    for (const Eigen::Matrix4d& frame : frames) {
        const Eigen::Vector3d origin = frame.topRightCorner<3, 1>();
        Box link;
        link.color = style.rigidLinkColor;
        if (boxBetween(previous, origin, size * style.rigidLinkHalfWidth, link)) list.boxes.push_back(link);
        previous = origin;
    }
    for (size_t j = 0; j + 1 < frames.size(); ++j) {  // the last frame is {r}, not a joint
        Box joint;
        joint.pose = frames[j];
        joint.halfExtents = size * Eigen::Vector3d(style.jointHalfSize, style.jointHalfSize, 1.6 * style.jointHalfSize);
        joint.color = style.jointColor;
        list.boxes.push_back(joint);
    }

    const LinkDivision& division = model.division();
    const int n = division.n;
    // the section enlarged by sectionScale up to a share of the length (a short link is not
    // drawn as a block), never below true size, nor thinner than minSectionFraction of L
    const auto drawnSection = [&](const Segment& segment) {
        const Eigen::Vector2d truth = sectionHalfExtents(segment);
        const Eigen::Vector2d enlarged = (style.sectionScale * truth).cwiseMin(style.maxSectionFraction * division.length);
        return Eigen::Vector2d(enlarged.cwiseMax(truth).cwiseMax(style.minSectionFraction * division.length));
    };
    std::vector<double> magnified(static_cast<size_t>(6 * n), 0.0);
    if (q)
        for (int k = 0; k < 6 * n; ++k) magnified[k] = style.magnify * q[k];
    const std::vector<Segment>& segments = model.definition().segments;

    // SDE markers only while they stand apart: beyond that they merge into a solid bar
    const auto markerHalfSize = [&](const Segment& segment) { return 1.4 * drawnSection(segment).maxCoeff(); };
    double largestMarker = 0.0;
    for (const Segment& segment : segments) largestMarker = std::max(largestMarker, markerHalfSize(segment));
    drawing.springsDistinguishable = n > 0 && largestMarker < 0.2 * division.length / n;
    // the division is shown by alternating colours and SDE markers while they stand apart, and
    // by ticks across the link beyond (alternation at n = 600 would only alias)
    const bool fewElements = drawing.springsDistinguishable;
    const bool colored = style.fieldAtSdes && style.fieldAtSdes->size() == static_cast<size_t>(n) && n > 0;
    drawing.firstElementBox = list.boxes.size();
    drawing.elementCount = division.elements.size();
    std::vector<Eigen::Matrix4d> poses;
    std::vector<Eigen::Vector2d> sections;
    for (int i = 0; i <= n; ++i) {
        const RigidElement& element = division.elements[i];
        const double middle = 0.5 * (element.x3begin + element.x3end);
        poses.push_back(model.elementPose(t, i, magnified.data()));
        sections.push_back(drawnSection(segments[segmentAt(segments, middle)]));
        Box box;
        // the pose is at the mass centre, which need not be the middle of the element
        box.pose = poses.back() * translationAlongZ(middle - element.x3c);
        box.halfExtents = Eigen::Vector3d(sections.back().x(), sections.back().y(), 0.5 * (element.x3end - element.x3begin));
        box.color = i % 2 == 0 || !fewElements ? style.elementColor : style.elementAltColor;
        if (colored) {
            // RFE i lies between SDE i and SDE i + 1: their mean (one of them at the ends)
            const std::vector<double>& f = *style.fieldAtSdes;
            const double value = i == 0 ? f[0] : i == n ? f[static_cast<size_t>(n - 1)]
                                                        : 0.5 * (f[static_cast<size_t>(i - 1)] + f[static_cast<size_t>(i)]);
            float rgb[3];
            fieldColor(value, style.fieldLo, style.fieldHi, rgb);
            box.color = {rgb[0], rgb[1], rgb[2], 1.0f};
        }
        list.boxes.push_back(box);
    }
    if (!fewElements) {
        const int every = (n + 19) / 20;  // at most some 20 ticks, each on an RFE join
        for (int i = every; i < n; i += every) {
            const RigidElement& element = division.elements[static_cast<size_t>(i)];
            const Eigen::Matrix4d& pose = poses[static_cast<size_t>(i)];
            const Eigen::Vector3d at = (pose * Eigen::Vector4d(0.0, 0.0, element.x3end - element.x3c, 1.0)).head<3>();
            for (int axis = 0; axis < 2; ++axis) {
                const Eigen::Vector3d across = 3.0 * sections[static_cast<size_t>(i)][axis] * pose.block<3, 1>(0, axis);
                list.lines.push_back({at - across, at + across, style.tickColor});
            }
        }
    }
    bool deformed = false;
    for (double v : magnified) deformed |= v != 0.0;
    if (style.ghost && deformed) {
        // the undeformed link: the long edges of its boxes, faint
        const Eigen::Matrix4d& r = frames.back();
        for (int i = 0; i <= n; ++i) {
            const RigidElement& element = division.elements[static_cast<size_t>(i)];
            const Eigen::Vector2d& h = sections[static_cast<size_t>(i)];
            for (int corner = 0; corner < 4; ++corner) {
                const double x = (corner & 1 ? 1 : -1) * h.x(), y = (corner & 2 ? 1 : -1) * h.y();
                list.lines.push_back({(r * Eigen::Vector4d(x, y, element.x3begin, 1.0)).head<3>(),
                                      (r * Eigen::Vector4d(x, y, element.x3end, 1.0)).head<3>(), style.ghostColor});
            }
        }
    }

    drawing.baseFrame = frames.back();
    drawing.tip = (poses.back() * Eigen::Vector4d(0.0, 0.0, division.elements[n].x3end - division.elements[n].x3c, 1.0)).head<3>();
    drawing.firstSpringBox = list.boxes.size();
    if (style.showSprings && drawing.springsDistinguishable) {
        for (int i = 1; i <= n; ++i) {
            const SpringDampingElement& sde = division.springs[i - 1];
            const Segment& segment = segments[segmentAt(segments, sde.x3e)];
            Box marker;
            const Eigen::Vector3d eta(sde.etaP[0], sde.etaP[1], sde.etaP[2]);
            marker.pose = poses[i];
            marker.pose.topRightCorner<3, 1>() = (poses[i] * eta.homogeneous()).head<3>();
            marker.halfExtents = Eigen::Vector3d::Constant(markerHalfSize(segment));
            marker.color = style.springColor;
            list.boxes.push_back(marker);
        }
        drawing.springCount = static_cast<size_t>(n);
    }

    if (style.tipTrail && style.tipTrail->size() >= 2) {
        // oldest first: fades from the background to the trail's colour
        const std::vector<Eigen::Vector3d>& trail = *style.tipTrail;
        for (size_t k = 1; k < trail.size(); ++k) {
            const float w = static_cast<float>(k) / static_cast<float>(trail.size() - 1);
            list.lines.push_back({trail[k - 1], trail[k], (1.0f - w) * list.background + w * style.trailColor});
        }
    }
    addAxes(list, Eigen::Matrix4d::Identity(), size * style.frameAxisLength);
    addAxes(list, frames.back(), size * style.frameAxisLength);
    if (style.gridStep > 0.0) addGrid(list, reach(model), style.gridStep, style.gridColor);
    return drawing;
}

}  // namespace rfem::render
