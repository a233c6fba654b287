// The ranges of every numeric scene key and the checks of a whole definition (validation.hpp).
#include "rfem/validation.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>

namespace rfem {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

ValueRange positive(const char* unit) { return {0.0, kInf, true, false, unit}; }
ValueRange nonNegative(const char* unit) { return {0.0, kInf, false, false, unit}; }
ValueRange anyValue(const char* unit) { return {-kInf, kInf, false, false, unit}; }
ValueRange integers(long lo, long hi) {
    return {static_cast<double>(lo), static_cast<double>(hi), false, false, "", true};
}

// "beam.segments[2].E" → "beam.segments[].E"
std::string withoutIndices(const std::string& key) {
    std::string out;
    for (size_t i = 0; i < key.size(); ++i) {
        out += key[i];
        if (key[i] == '[') {
            while (i + 1 < key.size() && key[i + 1] != ']') ++i;
        }
    }
    return out;
}

const std::map<std::string, ValueRange>& fixedRanges() {
    static const std::map<std::string, ValueRange> ranges = {
        {"time.end", positive("s")},
        {"beam.n", integers(0, kMaxRfes)},
        {"beam.segments[].length", positive("m")},
        {"beam.segments[].E", positive("Pa")},
        {"beam.segments[].G", positive("Pa")},
        {"beam.segments[].rho", positive("kg/m^3")},
        {"beam.segments[].F", positive("m^2")},
        {"beam.segments[].J1", positive("m^4")},
        {"beam.segments[].J2", positive("m^4")},
        {"beam.segments[].kappa", positive("m^4")},
        {"beam.segments[].a1", {1.0, kInf, false, false, "(shear form factor)"}},
        {"beam.segments[].a2", {1.0, kInf, false, false, "(shear form factor)"}},
        {"beam.segments[].e", anyValue("m")},
        {"beam.segments[].retardation", nonNegative("s")},
        {"model.gravity[]", anyValue("m/s^2")},
        {"damping.alpha", nonNegative("1/s")},
        {"damping.beta", nonNegative("s")},
        {"loads[].force[]", anyValue("N")},
        {"loads[].moment[]", anyValue("N m")},
        {"solver.rtol", {0.0, 1.0, true, true, ""}},
        {"solver.atol", {0.0, 1.0, true, true, ""}},
        {"solver.hht_alpha", {-1.0 / 3.0, 0.0, false, false, "(HHT-α)"}},
        {"solver.modes", integers(1, 6L * 200)},
        {"solver.max_order", integers(1, 5)},
        {"solver.max_steps", integers(1, 1'000'000'000'000L)},
        {"solver.divergence_limit", nonNegative("m (0: link length)")},
        {"base.joints[].a", anyValue("m")},
        {"base.joints[].alpha", anyValue("rad")},
        {"base.joints[].d", anyValue("m")},
        {"base.joints[].theta", anyValue("rad")},
        {"base.joints[].profile.value", anyValue("rad or m")},
        {"base.joints[].profile.from", anyValue("rad or m")},
        {"base.joints[].profile.to", anyValue("rad or m")},
        {"base.joints[].profile.initial", anyValue("rad or m")},
        {"base.joints[].profile.rate", anyValue("rad/s or m/s")},
        {"base.joints[].profile.start", nonNegative("s")},
        {"base.joints[].profile.duration", positive("s")},
        {"base.joints[].profile.times[]", nonNegative("s")},
        {"base.joints[].profile.values[]", anyValue("rad or m")},
        {"base.joints[].profile.velocities[]", anyValue("rad/s or m/s")},
        {"base.joints[].profile.accelerations[]", anyValue("rad/s^2 or m/s^2")},
    };
    return ranges;
}

double linkLength(const ModelDefinition& model) {
    double length = 0.0;
    for (const Segment& s : model.segments) length += s.length;
    return length;
}

// Collects the problems of one definition, in scene order.
class Checker {
public:
    Checker(const ModelDefinition& m, const SolverOptions& s, const TimeGrid& t) : model_(m), solver_(s), time_(t) {}

    void number(const std::string& key, double value) {
        const ValueRange range = parameterRange(key, model_, solver_, time_);
        if (!range.contains(value)) add(key, "must be " + range.describe());
    }
    void numbers(const std::string& key, const std::vector<double>& values) {
        for (size_t i = 0; i < values.size(); ++i) number(key + "[" + std::to_string(i) + "]", values[i]);
    }
    void vector3(const std::string& key, const Eigen::Vector3d& v) { numbers(key, {v[0], v[1], v[2]}); }
    void add(const std::string& key, const std::string& message) { problems_.push_back({key, message}); }

    std::vector<ValidationProblem> take() { return std::move(problems_); }

private:
    const ModelDefinition& model_;
    const SolverOptions& solver_;
    const TimeGrid& time_;
    std::vector<ValidationProblem> problems_;
};

void checkProfile(Checker& c, const std::string& path, const JointProfile& p) {
    switch (p.kind) {
        case JointProfile::Kind::Constant: c.number(path + ".value", p.initial); break;
        case JointProfile::Kind::Cycloidal:
            c.number(path + ".from", p.initial), c.number(path + ".to", p.final);
            c.number(path + ".start", p.start), c.number(path + ".duration", p.duration);
            break;
        case JointProfile::Kind::SpinUp:
            c.number(path + ".initial", p.initial), c.number(path + ".rate", p.rate);
            c.number(path + ".start", p.start), c.number(path + ".duration", p.duration);
            break;
        case JointProfile::Kind::Keyframes: {
            c.numbers(path + ".times", p.times), c.numbers(path + ".values", p.values);
            c.numbers(path + ".velocities", p.velocities), c.numbers(path + ".accelerations", p.accelerations);
            const std::string problem = validateProfile(p);
            if (problem.empty()) break;
            // the key at fault: a list whose length does not match the times, else the times
            const char* key = "times";
            if (p.times.size() >= 2 && p.values.size() != p.times.size()) key = "values";
            else if (!p.velocities.empty() && p.velocities.size() != p.times.size()) key = "velocities";
            else if (!p.accelerations.empty() && p.accelerations.size() != p.times.size()) key = "accelerations";
            c.add(path + "." + key, problem);
            break;
        }
    }
}

// A count from a time ratio must fit before anything converts it (integrate's output count,
// the integrators' steps per interval): above the bound, name both keys and the largest valid
// value of each. Checked only when both values are valid on their own.
void checkTimeRatios(Checker& c, const SolverOptions& solver, const TimeGrid& time) {
    const ValueRange endRange = parameterRange("time.end", {}, solver, time);
    const ValueRange intervalRange = parameterRange("time.output_dt", {}, solver, time);
    if (!endRange.contains(time.end) || !intervalRange.contains(time.outputInterval)) return;
    const double intervals = time.end / time.outputInterval;
    if (!(intervals <= kMaxOutputIntervals)) {
        c.add("time.output_dt", "time.end / time.output_dt = " + shortestDecimal(intervals) +
                                    " output intervals, more than the 2^52 ≈ 4.5e15 a run can count: with time.end = " +
                                    shortestDecimal(time.end) + " s, time.output_dt ≥ " +
                                    shortestDecimal(time.end / kMaxOutputIntervals) + " s; with time.output_dt = " +
                                    shortestDecimal(time.outputInterval) + " s, time.end ≤ " +
                                    shortestDecimal(time.outputInterval * kMaxOutputIntervals) + " s");
        return;
    }
    if (stepUse(solver) == StepUse::Adaptive || !std::isfinite(solver.dt) || !(solver.dt > 0.0)) return;
    const double steps = time.end / solver.dt;
    if (!(steps <= kMaxFixedSteps))
        c.add("solver.dt", methodName(solver.method) + " would take time.end / solver.dt = " + shortestDecimal(steps) +
                               " steps, more than the 2^51 ≈ 2.3e15 a run can count: with time.end = " +
                               shortestDecimal(time.end) + " s, solver.dt ≥ " + shortestDecimal(time.end / kMaxFixedSteps) +
                               " s; with solver.dt = " + shortestDecimal(solver.dt) + " s, time.end ≤ " +
                               shortestDecimal(solver.dt * kMaxFixedSteps) + " s");
}

}  // namespace

std::string shortestDecimal(double v) {
    std::string s;
    for (int digits = 15; digits <= 17; ++digits) {
        std::ostringstream out;
        out.precision(digits);
        out << v;
        s = out.str();
        if (!std::isfinite(v) || std::strtod(s.c_str(), nullptr) == v) break;
    }
    return s;
}

bool ValueRange::contains(double v) const {
    return std::isfinite(v) && (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi) &&
           (!integer || v == std::floor(v));
}

std::string ValueRange::describe() const {
    if (integer) return "an integer in [" + shortestDecimal(lo) + ", " + shortestDecimal(hi) + "]";
    const std::string u = unit.empty() ? "" : " " + unit;
    if (std::isinf(lo) && std::isinf(hi)) return "a finite number" + u;
    if (std::isinf(hi)) return std::string("a finite number ") + (loOpen ? "> " : "≥ ") + shortestDecimal(lo) + u;
    if (std::isinf(lo)) return std::string("a finite number ") + (hiOpen ? "< " : "≤ ") + shortestDecimal(hi) + u;
    return std::string("a number in ") + (loOpen ? "(" : "[") + shortestDecimal(lo) + ", " + shortestDecimal(hi) + (hiOpen ? ")" : "]") + u;
}

ValueRange parameterRange(const std::string& key, const ModelDefinition& model, const SolverOptions& solver,
                          const TimeGrid& time) {
    const std::string pattern = withoutIndices(key);
    if (pattern == "time.output_dt") return {0.0, time.end, true, false, "s (≤ time.end)"};
    if (pattern == "loads[].x3") return {0.0, linkLength(model), false, false, "m (on the link, 0 to L)"};
    if (pattern == "solver.dt") {
        if (!stepsWithinOutputInterval(solver)) return positive("s");
        // a scene written for gauss6 has a dt too long for these: say what to give instead
        const std::string m = methodName(solver.method);
        return {0.0, time.outputInterval, true, false,
                "s (≤ time.output_dt: " + m + " steps at most one output interval; give it a dt of its own, e.g. " +
                    (solver.method == Method::Newmark ? std::string("5e-4")
                                                      : std::string("below the stability limit 2√2/ω_max that `rfem run` prints")) +
                    ", with --set solver.dt=...; gauss6 and radau5 take longer steps)"};
    }
    const auto& fixed = fixedRanges();
    const auto it = fixed.find(pattern);
    if (it == fixed.end()) throw std::invalid_argument("rfem: '" + key + "' is not a numeric scene key");
    return it->second;
}

std::vector<ValidationProblem> validate(const ModelDefinition& model, const SolverOptions& solver, const TimeGrid& time) {
    Checker c(model, solver, time);
    c.number("time.end", time.end);
    c.number("time.output_dt", time.outputInterval);
    c.number("beam.n", model.n);
    if (model.segments.empty()) c.add("beam.segments", "must be a non-empty array of tables [[beam.segments]]");
    for (size_t i = 0; i < model.segments.size(); ++i) {
        const Segment& s = model.segments[i];
        const std::string p = "beam.segments[" + std::to_string(i) + "].";
        c.number(p + "length", s.length), c.number(p + "E", s.E), c.number(p + "G", s.G);
        c.number(p + "rho", s.rho), c.number(p + "F", s.F), c.number(p + "J1", s.J1);
        c.number(p + "J2", s.J2), c.number(p + "kappa", s.kappa), c.number(p + "a1", s.a1);
        c.number(p + "a2", s.a2), c.number(p + "e", s.e), c.number(p + "retardation", s.retardation);
        // plausibility: a shear centre lies within a few section sizes of the centroid (a thin
        // channel's at about its width, ~2√F); far beyond, the value was meant for another key
        const double size = std::sqrt(s.F);
        const auto brief = [](double v) {
            char text[32];
            std::snprintf(text, sizeof text, "%.3g", v);
            return std::string(text);
        };
        if (std::isfinite(s.e) && size > 0.0 && std::abs(s.e) > kMaxShearOffsetSizes * size)
            c.add(p + "e", "the shear-centre offset is " + brief(std::abs(s.e) / size) + " times the section's size √F = " +
                               brief(size) + " m; it must be within " + brief(kMaxShearOffsetSizes) +
                               " √F = " + brief(kMaxShearOffsetSizes * size) + " m" +
                               (std::abs(s.e) > 1e6 ? " (a value like this is a modulus: was it meant for E or G?)" : ""));
    }
    c.vector3("model.gravity", model.gravity);
    c.number("damping.alpha", model.rayleigh.alpha);
    c.number("damping.beta", model.rayleigh.beta);
    for (size_t i = 0; i < model.loads.size(); ++i) {
        const std::string p = "loads[" + std::to_string(i) + "].";
        c.number(p + "x3", model.loads[i].x3);
        c.vector3(p + "force", model.loads[i].force);
        c.vector3(p + "moment", model.loads[i].moment);
    }
    c.number("solver.rtol", solver.rtol);
    c.number("solver.atol", solver.atol);
    c.number("solver.dt", solver.dt);
    c.number("solver.hht_alpha", solver.hhtAlpha);
    c.number("solver.modes", solver.modes);
    c.number("solver.max_order", solver.maxOrder);
    c.number("solver.max_steps", static_cast<double>(solver.maxSteps));
    c.number("solver.divergence_limit", solver.divergenceLimit);
    checkTimeRatios(c, solver, time);
    if (!methodInfo(solver.method).integratesExact && model.variant == Variant::Exact)
        c.add("solver.method", "\"" + methodName(solver.method) +
                                   "\" projects on the modes of the small-deflection model and cannot integrate "
                                   "model.variant = \"exact\"; valid with it: " + methodNamesOtherThan(solver.method));
    const Eigen::Matrix4d& T = model.base.lastToBase;
    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
    const bool rigid = T.allFinite() && (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-9 &&
                       R.determinant() > 0.0 && T.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1));
    if (!rigid)
        c.add("base.to_r", "must be a 4×4 rigid transform as 4 rows of 4 numbers, last row [0, 0, 0, 1] whose 3×3 "
                           "block is a rotation (orthonormal, det +1)");
    for (size_t i = 0; i < model.base.joints.size(); ++i) {
        const DhJoint& j = model.base.joints[i];
        const std::string p = "base.joints[" + std::to_string(i) + "]";
        c.number(p + ".a", j.a), c.number(p + ".alpha", j.alpha), c.number(p + ".d", j.d), c.number(p + ".theta", j.theta);
        checkProfile(c, p + ".profile", j.profile);
    }
    std::vector<ValidationProblem> problems = c.take();
    // the planar condition needs a valid base motion and grid to sample; it is checked last
    if (model.coordinates == Coordinates::Planar && problems.empty()) {
        if (solver.method == Method::Modal)
            problems.push_back({"model.coordinates", "\"planar\" cannot be combined with solver.method = \"modal\" "
                                                     "(its modes are those of the full coordinates); use \"full\""});
        for (ValidationProblem& p : planarMotion(model, time).problems) problems.push_back(std::move(p));
    }
    return problems;
}

std::string describeProblems(const std::vector<ValidationProblem>& problems) {
    std::string out;
    for (const ValidationProblem& p : problems) out += (out.empty() ? "" : "; ") + p.key + ": " + p.message;
    return out;
}

}  // namespace rfem
