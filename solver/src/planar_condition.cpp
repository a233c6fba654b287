// The condition of model.coordinates = "planar" (validation.hpp, planarMotion): the link stays in
// a plane through its axis when reflection in that plane maps the model onto itself. Checked per
// cause, so that a refusal names the joint, load, gravity or segment that breaks it.
#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <string>

#include "rfem/validation.hpp"

namespace rfem {
namespace {

constexpr int kSamples = 128;         // base poses sampled over [0, time.end]
constexpr double kRelativeTol = 1e-9;  // of a direction's length: rounding of π/2 etc. passes

std::string brief(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", v);
    return text;
}

std::string axisName(int axis) { return "axis " + std::to_string(axis + 1) + " of {r}"; }

std::string vectorText(const Eigen::Vector3d& v) {
    return "(" + brief(v[0]) + ", " + brief(v[1]) + ", " + brief(v[2]) + ")";
}

bool isMoving(const DhJoint& j) { return j.profile.kind != JointProfile::Kind::Constant; }

// The problems of the plane normal to `normal` (0 or 1), each at its key.
std::vector<ValidationProblem> problemsOfPlane(const ModelDefinition& model, const TimeGrid& time, int normal) {
    std::vector<ValidationProblem> out;
    const std::string plane = "the plane normal to " + axisName(normal);
    const std::string lead = "model.coordinates = \"planar\" needs the link to stay in " + plane + ": ";
    const Eigen::Vector3d n = Eigen::Vector3d::Unit(normal);
    const size_t joints = model.base.joints.size();
    std::vector<bool> jointFailed(joints, false);
    bool gravityFailed = false;
    for (int k = 0; k <= kSamples; ++k) {
        const double t = time.end * k / kSamples;
        const std::vector<Eigen::Matrix4d> frames = jointFrames(model.base, t);
        const Eigen::Matrix3d Rr = frames.back().topLeftCorner<3, 3>();
        for (size_t j = 0; j < joints; ++j) {
            const DhJoint& joint = model.base.joints[j];
            if (jointFailed[j] || !isMoving(joint)) continue;
            // the joint's axis Z_j (Craig's modified convention), in {r} axes
            const Eigen::Vector3d axis = Rr.transpose() * frames[j].block<3, 1>(0, 2);
            const bool rotary = joint.type == DhJoint::Type::Rotary;
            const double off = rotary ? (axis - axis.dot(n) * n).norm() : std::abs(axis.dot(n));
            if (off > kRelativeTol) {
                jointFailed[j] = true;
                out.push_back({"base.joints[" + std::to_string(j) + "]",
                               lead + (rotary ? "this rotary joint turns about " : "this sliding joint slides along ") +
                                   vectorText(axis) + " in {r} axes at t = " + brief(t) + " s, " +
                                   (rotary ? "not about the plane's normal" : "out of the plane") +
                                   "; use model.coordinates = \"full\""});
            }
        }
        const Eigen::Vector3d g = Rr.transpose() * model.gravity;
        if (!gravityFailed && std::abs(g.dot(n)) > kRelativeTol * g.norm()) {
            gravityFailed = true;
            out.push_back({"model.gravity", lead + "gravity has " + brief(g.dot(n)) + " m/s^2 along " + axisName(normal) +
                                                " at t = " + brief(t) + " s, out of the plane; use model.coordinates = \"full\""});
        }
    }
    for (size_t i = 0; i < model.loads.size(); ++i) {
        const PointLoad& load = model.loads[i];
        const std::string p = "loads[" + std::to_string(i) + "]";
        if (load.force.dot(n) != 0.0)
            out.push_back({p + ".force", lead + "the load's force has " + brief(load.force.dot(n)) + " N along " +
                                             axisName(normal) + ", out of the plane; use model.coordinates = \"full\""});
        const Eigen::Vector3d inPlaneMoment = load.moment - load.moment.dot(n) * n;
        if (inPlaneMoment.norm() != 0.0)
            out.push_back({p + ".moment", lead + "the load's moment " + vectorText(load.moment) +
                                              " N m is not along the plane's normal " + axisName(normal) +
                                              " (it twists or bends the link out of the plane); use model.coordinates = \"full\""});
    }
    if (normal == 1)
        for (size_t i = 0; i < model.segments.size(); ++i)
            if (model.segments[i].e != 0.0)
                out.push_back({"beam.segments[" + std::to_string(i) + "].e",
                               lead + "the shear-centre offset e = " + brief(model.segments[i].e) +
                                   " m lies along axis 2 of {r}, out of the plane, and couples the in-plane bending "
                                   "with twist; use model.coordinates = \"full\""});
    return out;
}

}  // namespace

PlanarMotion planarMotion(const ModelDefinition& model, const TimeGrid& time) {
    // the candidate plane: normal to the first moving rotary joint's axis where that is axis 1
    // or 2 of {r}; else both are tried, axis 2 (the spin axis of the scenes) first
    std::vector<int> candidates = {1, 0};
    const std::vector<Eigen::Matrix4d> frames = jointFrames(model.base, 0.0);
    const Eigen::Matrix3d Rr = frames.back().topLeftCorner<3, 3>();
    for (size_t j = 0; j < model.base.joints.size(); ++j) {
        const DhJoint& joint = model.base.joints[j];
        if (!isMoving(joint) || joint.type != DhJoint::Type::Rotary) continue;
        const Eigen::Vector3d axis = Rr.transpose() * frames[j].block<3, 1>(0, 2);
        if (std::abs(std::abs(axis[0]) - 1.0) <= kRelativeTol) candidates = {0};
        else if (std::abs(std::abs(axis[1]) - 1.0) <= kRelativeTol) candidates = {1};
        else {
            PlanarMotion none;
            none.problems.push_back({"base.joints[" + std::to_string(j) + "]",
                                     "model.coordinates = \"planar\" needs the link to stay in one plane through its axis: "
                                     "this rotary joint turns about " + vectorText(axis) +
                                         " in {r} axes, neither axis 1 nor axis 2 of {r}; use model.coordinates = \"full\""});
            return none;
        }
        break;
    }
    PlanarMotion best;
    for (int normal : candidates) {
        std::vector<ValidationProblem> problems = problemsOfPlane(model, time, normal);
        if (problems.empty()) {
            best.normalAxis = normal;
            best.problems.clear();
            return best;
        }
        if (best.problems.empty() || problems.size() < best.problems.size()) best.problems = std::move(problems);
    }
    return best;
}

}  // namespace rfem
