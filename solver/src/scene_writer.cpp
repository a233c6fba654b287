// Scene → TOML text, written so that parseScene reads back the identical Scene.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "rfem/scene.hpp"

namespace rfem {
namespace {

// The shortest decimal that reads back as v (0.1, not 0.10000000000000001).
std::string num(double v) {
    std::string s;
    for (int digits = 15; digits <= 17; ++digits) {
        std::ostringstream out;
        out << std::setprecision(digits) << v;
        s = out.str();
        if (!std::isfinite(v) || std::strtod(s.c_str(), nullptr) == v) break;
    }
    // TOML needs a float to look like one when it came from a float
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
}

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (c == '\n') {
            out += "\\n";
        } else if (u < 0x20 || u == 0x7f) {  // TOML forbids raw control characters in strings
            char escape[8];
            std::snprintf(escape, sizeof escape, "\\u%04X", u);
            out += escape;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

std::string numbers(const std::vector<double>& v) {
    std::string out = "[";
    for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + num(v[i]);
    return out + "]";
}

std::string vec3(const Eigen::Vector3d& v) { return numbers({v[0], v[1], v[2]}); }

void writeProfile(std::ostream& out, const JointProfile& p) {
    out << "[base.joints.profile]\n";
    switch (p.kind) {
        case JointProfile::Kind::Constant:
            out << "kind = \"constant\"\nvalue = " << num(p.initial) << "\n";
            break;
        case JointProfile::Kind::Cycloidal:
            out << "kind = \"cycloidal\"\nfrom = " << num(p.initial) << "\nto = " << num(p.final)
                << "\nstart = " << num(p.start) << "\nduration = " << num(p.duration) << "\n";
            break;
        case JointProfile::Kind::SpinUp:
            out << "kind = \"spin-up\"\ninitial = " << num(p.initial) << "\nrate = " << num(p.rate)
                << "\nstart = " << num(p.start) << "\nduration = " << num(p.duration) << "\n";
            break;
        case JointProfile::Kind::Keyframes:
            out << "kind = \"keyframes\"\ntimes = " << numbers(p.times) << "\nvalues = " << numbers(p.values) << "\n";
            if (!p.velocities.empty()) out << "velocities = " << numbers(p.velocities) << "\n";
            if (!p.accelerations.empty()) out << "accelerations = " << numbers(p.accelerations) << "\n";
            break;
    }
}

}  // namespace

std::string sceneToToml(const Scene& s) {
    std::ostringstream out;
    out << "title = " << quoted(s.title) << "\n\n";
    out << "[time]\nend = " << num(s.time.end) << "\noutput_dt = " << num(s.time.outputInterval) << "\n\n";
    out << "[beam]\nn = " << s.model.n << "\n";
    for (const Segment& g : s.model.segments)
        out << "\n[[beam.segments]]\nlength = " << num(g.length) << "\nE = " << num(g.E) << "\nG = " << num(g.G)
            << "\nrho = " << num(g.rho) << "\nF = " << num(g.F) << "\nJ1 = " << num(g.J1) << "\nJ2 = " << num(g.J2)
            << "\nkappa = " << num(g.kappa) << "\na1 = " << num(g.a1) << "\na2 = " << num(g.a2)
            << "\ne = " << num(g.e) << "\nretardation = " << num(g.retardation) << "\n";
    out << "\n[model]\nvariant = " << quoted(variantName(s.model.variant))
        << "\nsde_rotation = " << quoted(sdeRotationName(s.model.sdeRotation))
        << "\ncoordinates = " << quoted(coordinatesName(s.model.coordinates)) << "\ngravity = " << vec3(s.model.gravity) << "\n";
    out << "\n[damping]\nalpha = " << num(s.model.rayleigh.alpha) << "\nbeta = " << num(s.model.rayleigh.beta) << "\n";
    for (const PointLoad& l : s.model.loads)
        out << "\n[[loads]]\nx3 = " << num(l.x3) << "\nforce = " << vec3(l.force) << "\nmoment = " << vec3(l.moment) << "\n";
    // a proposed step is written as it was given: neither method nor dt (parseScene reads it back)
    out << "\n[solver]\n";
    if (!s.solver.proposeDt) out << "method = " << quoted(methodName(s.solver.method)) << "\ndt = " << num(s.solver.dt) << "\n";
    out << "rtol = " << num(s.solver.rtol)
        << "\natol = " << num(s.solver.atol) << "\njacobian = " << quoted(jacobianName(s.solver.jacobian))
        << "\nhht_alpha = " << num(s.solver.hhtAlpha) << "\nfixed_step = " << (s.solver.fixedStep ? "true" : "false")
        << "\nmodes = " << s.solver.modes << "\ncheck_stability = " << (s.solver.checkStability ? "true" : "false")
        << "\nmax_order = " << s.solver.maxOrder << "\nmax_steps = " << s.solver.maxSteps << "\ndivergence_limit = " << num(s.solver.divergenceLimit) << "\n";
    out << "\n[base]\nto_r = [";
    for (int i = 0; i < 4; ++i)
        out << (i ? ", " : "") << numbers({s.model.base.lastToBase(i, 0), s.model.base.lastToBase(i, 1),
                                          s.model.base.lastToBase(i, 2), s.model.base.lastToBase(i, 3)});
    out << "]\n";
    for (const DhJoint& j : s.model.base.joints) {
        out << "\n[[base.joints]]\ntype = " << (j.type == DhJoint::Type::Rotary ? "\"rotary\"" : "\"sliding\"")
            << "\na = " << num(j.a) << "\nalpha = " << num(j.alpha) << "\nd = " << num(j.d) << "\ntheta = " << num(j.theta) << "\n";
        writeProfile(out, j.profile);
    }
    return out.str();
}

}  // namespace rfem
