#include "render/camera_frames.hpp"

#include <algorithm>
#include <cmath>

#include "rfem/base_motion.hpp"

namespace rfem::render {

std::string parseCameraFrame(const std::string& text, CameraFrame& out) {
    if (text == "0" || text == "fixed") out = CameraFrame::Fixed;
    else if (text == "r" || text == "base") out = CameraFrame::Base;
    else if (text == "tip") out = CameraFrame::Tip;
    else return "frame '" + text + "': use 0 (fixed {0}), r (the base frame {r}, co-rotating) or tip";
    return "";
}

const char* cameraFrameName(CameraFrame frame) {
    switch (frame) {
        case CameraFrame::Fixed: return "{0} fixed";
        case CameraFrame::Base: return "{r} co-rotating";
        case CameraFrame::Tip: return "tip";
    }
    return "?";
}

Eigen::Matrix4d cameraFrameToWorld(CameraFrame frame, const ManipulatorDrawing& drawing) {
    if (frame == CameraFrame::Fixed) return Eigen::Matrix4d::Identity();
    const Eigen::Matrix4d& r = drawing.baseFrame;
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<3, 1>(0, 0) = r.block<3, 1>(0, 2);   // x: along the link
    m.block<3, 1>(0, 1) = r.block<3, 1>(0, 1);   // y: y_r
    m.block<3, 1>(0, 2) = -r.block<3, 1>(0, 0);  // z (up): −x_r; z_r × y_r = −x_r keeps it right-handed
    m.topRightCorner<3, 1>() = frame == CameraFrame::Tip ? drawing.tip : Eigen::Vector3d(r.topRightCorner<3, 1>());
    return m;
}

DrawList expressedIn(const DrawList& list, const Eigen::Matrix4d& frameToWorld) {
    Eigen::Matrix4d worldToFrame = Eigen::Matrix4d::Identity();
    worldToFrame.topLeftCorner<3, 3>() = frameToWorld.topLeftCorner<3, 3>().transpose();
    worldToFrame.topRightCorner<3, 1>() = -worldToFrame.topLeftCorner<3, 3>() * frameToWorld.topRightCorner<3, 1>();
    DrawList out = list;
    for (Box& box : out.boxes) box.pose = worldToFrame * box.pose;
    for (Line& line : out.lines) {
        line.a = (worldToFrame * line.a.homogeneous()).head<3>();
        line.b = (worldToFrame * line.b.homogeneous()).head<3>();
    }
    return out;
}

Bounds linkBounds(const ManipulatorDrawing& drawing, const Eigen::Matrix4d& worldToFrame) {
    DrawList link;
    for (std::size_t i = 0; i < drawing.elementCount; ++i) {
        Box box = drawing.list.boxes[drawing.firstElementBox + i];
        box.pose = worldToFrame * box.pose;
        link.boxes.push_back(box);
    }
    return boxBounds(link);
}

Bounds framingSubject(CameraFrame frame, const std::vector<ManipulatorDrawing>& drawings) {
    Bounds subject;
    for (const ManipulatorDrawing& d : drawings) {
        if (frame == CameraFrame::Fixed) {
            subject.add(boxBounds(d.list));
            continue;
        }
        const Eigen::Matrix4d toWorld = cameraFrameToWorld(frame, d);
        Eigen::Matrix4d toFrame = Eigen::Matrix4d::Identity();
        toFrame.topLeftCorner<3, 3>() = toWorld.topLeftCorner<3, 3>().transpose();
        toFrame.topRightCorner<3, 1>() = -toFrame.topLeftCorner<3, 3>() * toWorld.topRightCorner<3, 1>();
        if (frame == CameraFrame::Base) {
            subject.add(linkBounds(d, toFrame));
            subject.add(Eigen::Vector3d::Zero());
            continue;
        }
        // at the tip: a close-up of the link's outer third around the tip (the frame's origin)
        ManipulatorDrawing outer = d;
        const Eigen::Vector3d tipNow = d.tip;
        double length = 0.0;
        for (std::size_t i = 0; i < d.elementCount; ++i)
            length += 2.0 * d.list.boxes[d.firstElementBox + i].halfExtents.z();
        outer.list.boxes.clear();
        for (std::size_t i = 0; i < d.elementCount; ++i) {
            const Box& box = d.list.boxes[d.firstElementBox + i];
            if ((box.pose.topRightCorner<3, 1>() - tipNow).norm() < length / 3.0) outer.list.boxes.push_back(box);
        }
        outer.firstElementBox = 0, outer.elementCount = outer.list.boxes.size();
        Bounds near = linkBounds(outer, toFrame);
        if (near.empty()) continue;
        near.add(-near.lo), near.add(-near.hi);  // centred on the tip, which the camera follows
        subject.add(near);
    }
    return subject;
}

std::vector<Eigen::Vector3d> framingPoints(CameraFrame frame, const std::vector<ManipulatorDrawing>& drawings) {
    std::vector<Eigen::Vector3d> points;
    const auto addCorners = [&](const Box& box, const Eigen::Matrix4d& toFrame) {
        for (int corner = 0; corner < 8; ++corner) {
            const Eigen::Vector3d local((corner & 1 ? 1 : -1) * box.halfExtents.x(), (corner & 2 ? 1 : -1) * box.halfExtents.y(),
                                        (corner & 4 ? 1 : -1) * box.halfExtents.z());
            points.push_back((toFrame * box.pose * local.homogeneous()).head<3>());
        }
    };
    if (frame == CameraFrame::Tip) return points;  // the close-up's bounds are its subject
    for (const ManipulatorDrawing& d : drawings) {
        const Eigen::Matrix4d toWorld = cameraFrameToWorld(frame, d);
        Eigen::Matrix4d toFrame = Eigen::Matrix4d::Identity();
        toFrame.topLeftCorner<3, 3>() = toWorld.topLeftCorner<3, 3>().transpose();
        toFrame.topRightCorner<3, 1>() = -toFrame.topLeftCorner<3, 3>() * toWorld.topRightCorner<3, 1>();
        const std::size_t every = std::max<std::size_t>(1, d.elementCount / 24);
        for (std::size_t i = 0; i < d.elementCount; ++i)
            if (i % every == 0 || i + 1 == d.elementCount) addCorners(d.list.boxes[d.firstElementBox + i], toFrame);
        if (frame == CameraFrame::Fixed)  // the rigid chain too
            for (std::size_t b = 0; b < d.firstElementBox; ++b) addCorners(d.list.boxes[b], toFrame);
    }
    if (frame == CameraFrame::Base) points.push_back(Eigen::Vector3d::Zero());  // {r}'s origin, as framingSubject
    return points;
}

double niceGridStep(double extent, int cells) {
    const double raw = std::max(extent, 1e-6) / std::max(cells, 1);
    const double decade = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (m * decade >= raw) return m * decade;
    return 10.0 * decade;
}

void addFramedGrid(DrawList& list, CameraFrame frame, const Bounds& subject, const Eigen::Vector4f& color) {
    if (subject.empty()) return;
    const Eigen::Vector3d size = subject.hi - subject.lo;
    const double extent = std::max({size.x(), size.y(), 0.2 * size.z(), 1e-3});
    const double step = niceGridStep(extent);
    const double margin = 0.15 * extent;
    const double z = frame == CameraFrame::Fixed ? 0.0 : subject.lo.z() - 0.05 * extent;
    const double x0 = step * std::floor((subject.lo.x() - margin) / step), x1 = step * std::ceil((subject.hi.x() + margin) / step);
    const double y0 = step * std::floor((subject.lo.y() - margin) / step), y1 = step * std::ceil((subject.hi.y() + margin) / step);
    for (double x = x0; x <= x1 + 1e-9 * step; x += step)
        list.lines.push_back({Eigen::Vector3d(x, y0, z), Eigen::Vector3d(x, y1, z), color});
    for (double y = y0; y <= y1 + 1e-9 * step; y += step)
        list.lines.push_back({Eigen::Vector3d(x0, y, z), Eigen::Vector3d(x1, y, z), color});
}

}  // namespace rfem::render

namespace rfem::render {

std::vector<Eigen::Vector3d> trailInFrame(CameraFrame frame, const Model& model, const std::vector<TipPoint>& tips,
                                          const Eigen::Matrix4d& baseNow) {
    std::vector<Eigen::Vector3d> trail;
    trail.reserve(tips.size());
    if (frame == CameraFrame::Fixed) {
        for (const TipPoint& p : tips) trail.push_back(p.position);
        return trail;
    }
    for (const TipPoint& p : tips) {
        const Eigen::Matrix4d A0 = evaluateBase(model.definition().base, p.t).A0;
        const Eigen::Vector3d inR = A0.topLeftCorner<3, 3>().transpose() * (p.position - A0.topRightCorner<3, 1>());
        trail.push_back((baseNow * inR.homogeneous()).head<3>());
    }
    return trail;
}

}  // namespace rfem::render
