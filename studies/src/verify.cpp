// rfem verify's study (verify.hpp): static solves and natural modes of the clamped link at each
// n, against Timoshenko/Saint-Venant theory by transfer matrices and the division's own formula.
#include "rfem/studies/verify.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "rfem/analysis.hpp"
#include "rfem/simulation.hpp"

namespace rfem::studies {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRoundOff = 1e-12;  // relative errors below are taken as exact

double linkLength(const std::vector<Segment>& segments) {
    double L = 0.0;
    for (const Segment& s : segments) L += s.length;
    return L;
}

// The four static compliances [m/N, m/(N m)] of Timoshenko theory for the stepped beam.
struct Compliances {
    double force1 = 0.0, force2 = 0.0, moment2 = 0.0, moment1 = 0.0;
};

Compliances beamCompliances(const std::vector<Segment>& segments) {
    const double L = linkLength(segments);
    Compliances c;
    double a = 0.0;
    for (const Segment& s : segments) {
        const double b = a + s.length;
        const double i2 = (std::pow(L - a, 3) - std::pow(L - b, 3)) / 3.0;  // ∫(L − x)² dx
        const double i1 = (std::pow(L - a, 2) - std::pow(L - b, 2)) / 2.0;  // ∫(L − x) dx
        c.force1 += i2 / (s.E * s.J2) + s.a1 * s.length / (s.G * s.F) + s.e * s.e * s.length / (s.G * s.kappa);
        c.force2 += i2 / (s.E * s.J1) + s.a2 * s.length / (s.G * s.F);
        c.moment2 += i1 / (s.E * s.J2);
        c.moment1 += i1 / (s.E * s.J1);
        a = b;
    }
    return c;
}

// The same for the chain of springs of the division (exact for the RFEM at this n).
Compliances divisionCompliances(const LinkDivision& d) {
    Compliances c;
    for (const SpringDampingElement& sde : d.springs) {
        const double arm = d.length - sde.x3e, e = sde.etaP[1];
        c.force1 += arm * arm / sde.k[1] + 1.0 / sde.c[0] + e * e / sde.k[2];
        c.force2 += arm * arm / sde.k[0] + 1.0 / sde.c[1];
        c.moment2 += arm / sde.k[1];
        c.moment1 += arm / sde.k[0];
    }
    return c;
}

// Timoshenko bending in one plane, harmonic at ω: EJψ'' + Q = −ρJω²ψ, Q' = −ρFω²w with the shear
// force Q = (GF/a)(w' − ψ). In z = [w, ψ, M = EJψ', V = −Q]: w' = ψ − V a/(GF), ψ' = M/(EJ),
// M' = V − ρJω²ψ, V' = ρFω²w (Euler–Bernoulli's w'''' = (ρFω²/EJ) w as a, ρJ → 0); z' = A z per
// segment. Clamped at 0 (w = ψ = 0), free at L (M = V = 0): the frequency equation is the
// determinant of the (M, V) block of the transfer matrix.
struct PlaneProperties {
    double EJ, shear, rhoJ, rhoF, length;  // shear = GF/a
};

double bendingDeterminant(const std::vector<PlaneProperties>& parts, double omega) {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    for (const PlaneProperties& p : parts) {
        Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
        A(0, 1) = 1.0, A(0, 3) = -1.0 / p.shear;
        A(1, 2) = 1.0 / p.EJ;
        A(2, 1) = -omega * omega * p.rhoJ, A(2, 3) = 1.0;
        A(3, 0) = omega * omega * p.rhoF;
        const Eigen::Matrix4d step = (A * p.length).exp();
        T = step * T;
    }
    return T(2, 2) * T(3, 3) - T(2, 3) * T(3, 2);
}

// Torsion: z = [θ, T], θ' = T/(Gκ), T' = −ω² ρ(J1 + J2) θ; clamped, free: T(L) = 0.
double torsionDeterminant(const std::vector<Segment>& segments, double omega) {
    Eigen::Matrix2d T = Eigen::Matrix2d::Identity();
    for (const Segment& s : segments) {
        Eigen::Matrix2d A;
        A << 0.0, 1.0 / (s.G * s.kappa), -omega * omega * s.rho * (s.J1 + s.J2), 0.0;
        T = (A * s.length).exp() * T;
    }
    return T(1, 1);
}

// The lowest positive root of f, scanning up from guess/1000 in steps of 0.5 %, then bisection.
template <class F>
double lowestRoot(F f, double guess) {
    double lo = 1e-3 * guess, flo = f(lo);
    for (int k = 0; k < 4000; ++k) {
        const double hi = lo * 1.005, fhi = f(hi);
        if ((flo < 0) != (fhi < 0)) {
            double a = lo, b = hi, fa = flo;
            for (int it = 0; it < 200 && b - a > 1e-15 * b; ++it) {
                const double m = 0.5 * (a + b), fm = f(m);
                if ((fa < 0) != (fm < 0)) b = m;
                else a = m, fa = fm;
            }
            return 0.5 * (a + b);
        }
        lo = hi, flo = fhi;
    }
    throw std::invalid_argument("verify: no root of the frequency equation below 20000 × the estimate");
}

std::vector<PlaneProperties> plane(const std::vector<Segment>& segments, bool axis1) {
    std::vector<PlaneProperties> parts;
    for (const Segment& s : segments) {
        const double J = axis1 ? s.J2 : s.J1, a = axis1 ? s.a1 : s.a2;
        parts.push_back({s.E * J, s.G * s.F / a, s.rho * J, s.rho * s.F, s.length});
    }
    return parts;
}

// The clamped link at rest: no base motion, no gravity, the given tip load.
ModelDefinition clampedLink(const Scene& scene, int n, const Eigen::Vector3d& force, const Eigen::Vector3d& moment) {
    ModelDefinition d;
    d.segments = scene.model.segments;
    d.n = n;
    d.variant = Variant::StaticLinear;
    if (force.norm() + moment.norm() > 0.0) d.loads.push_back({linkLength(d.segments), force, moment});
    return d;
}

TipDisplacement staticTip(const Scene& scene, int n, const Eigen::Vector3d& force, const Eigen::Vector3d& moment) {
    SolverOptions o;
    o.method = Method::Static;
    o.rtol = 1e-12, o.atol = 1e-16;
    const Model model(clampedLink(scene, n, force, moment));
    const RunResult r = integrate(model, o, TimeGrid{1.0, 1.0});
    if (r.status != RunStatus::Ok || r.samples.empty())
        throw std::invalid_argument("verify: the static solve at n = " + std::to_string(n) + " failed: " + r.message);
    return r.samples.front().tip;
}

// The first mode in which the kinetic energy of the given coordinates (indices 0..5 of an RFE)
// dominates: its frequency [rad/s].
double firstModeOf(const NaturalModes& modes, const Eigen::VectorXd& mass, std::initializer_list<int> coords) {
    for (int m = 0; m < modes.omega.size(); ++m) {
        double share = 0.0, total = 0.0;
        for (int k = 0; k < modes.shapes.rows(); ++k) {
            const double energy = mass[k] * modes.shapes(k, m) * modes.shapes(k, m);
            total += energy;
            for (int c : coords)
                if (k % 6 == c) share += energy;
        }
        if (share > 0.5 * total) return modes.omega[m];
    }
    return kNaN;
}

void fillErrors(VerifyQuantity& q) {
    for (size_t k = 0; k < q.value.size(); ++k) {
        q.error.push_back(q.available ? std::abs(q.value[k] - q.theory) / std::abs(q.theory) : kNaN);
        // no order between errors at round-off (the quantities the division gets exactly)
        const bool resolved = k > 0 && q.error[k - 1] > kRoundOff && q.error[k] > kRoundOff;
        q.order.push_back(resolved ? std::log2(q.error[k - 1] / q.error[k]) : kNaN);
        if (q.hasDivisionFormula) q.divisionError.push_back(std::abs(q.value[k] - q.division[k]) / std::abs(q.division[k]));
    }
}

std::string formatted(double v, const char* format = "%.6e") {
    if (!std::isfinite(v)) return "";
    char text[40];
    std::snprintf(text, sizeof text, format, v);
    return text;
}

}  // namespace

std::vector<int> verifyDivisions() { return {3, 6, 12, 24, 48, 96}; }

VerifyResult runVerify(const Scene& scene, const std::vector<int>& ns) {
    VerifyResult result;
    result.ns = ns;
    const std::vector<Segment>& segments = scene.model.segments;
    bool offset = false;
    for (const Segment& s : segments) offset = offset || s.e != 0.0;
    const Compliances beam = beamCompliances(segments);

    const auto named = [](const char* key, const char* label, const char* unit) {
        VerifyQuantity q;
        q.key = key, q.label = label, q.unit = unit;
        return q;
    };
    VerifyQuantity f1 = named("tip_force_1", "u1 / P1, tip force along 1", "m/N");
    VerifyQuantity f2 = named("tip_force_2", "u2 / P2, tip force along 2", "m/N");
    VerifyQuantity m2 = named("tip_moment_2", "u1 / M2, tip moment about 2", "m/(N m)");
    VerifyQuantity m1 = named("tip_moment_1", "u2 / M1, tip moment about -1", "m/(N m)");
    VerifyQuantity b1 = named("bending_1", "first bending frequency, along 1", "rad/s");
    VerifyQuantity b2 = named("bending_2", "first bending frequency, along 2", "rad/s");
    VerifyQuantity tw = named("torsion", "first torsion frequency", "rad/s");
    f1.theory = beam.force1, f2.theory = beam.force2, m2.theory = beam.moment2, m1.theory = beam.moment1;
    for (VerifyQuantity* q : {&f1, &f2, &m2, &m1}) q->hasDivisionFormula = true;
    if (offset) {  // measured on the paper's link: with e = 0 all three converge at order 2 to the theory
        b1.available = b2.available = tw.available = false;
        b1.why = b2.why = tw.why =
            "a shear-centre offset e != 0 puts the SDEs off the mass centres: bending along 1 couples with twist, "
            "along 2 with stretching; no uncoupled theory";
    }

    for (int n : ns) {
        const LinkDivision division = divideLink(segments, n);
        const Compliances exact = divisionCompliances(division);
        f1.value.push_back(-staticTip(scene, n, {1, 0, 0}, {0, 0, 0}).U2);   // U2 = −u1
        f2.value.push_back(-staticTip(scene, n, {0, 1, 0}, {0, 0, 0}).U3);   // U3 = −u2
        m2.value.push_back(-staticTip(scene, n, {0, 0, 0}, {0, 1, 0}).U2);
        m1.value.push_back(-staticTip(scene, n, {0, 0, 0}, {-1, 0, 0}).U3);
        f1.division.push_back(exact.force1), f2.division.push_back(exact.force2);
        m2.division.push_back(exact.moment2), m1.division.push_back(exact.moment1);

        const Model model(clampedLink(scene, n, {0, 0, 0}, {0, 0, 0}));
        const NaturalModes modes = naturalModes(model, model.dofs());
        const Eigen::VectorXd mass = massDiagonal(model);
        b1.value.push_back(firstModeOf(modes, mass, {0, 4}));  // x1 and φ2
        b2.value.push_back(firstModeOf(modes, mass, {1, 3}));  // x2 and φ1
        tw.value.push_back(firstModeOf(modes, mass, {5}));
    }
    const double guess1 = std::isfinite(b1.value.front()) ? b1.value.front() : 1.0;
    const double guess2 = std::isfinite(b2.value.front()) ? b2.value.front() : 1.0;
    const double guessT = std::isfinite(tw.value.front()) ? tw.value.front() : 1.0;
    if (b1.available) {
        const auto parts = plane(segments, true);
        b1.theory = lowestRoot([&](double w) { return bendingDeterminant(parts, w); }, guess1);
    }
    if (b2.available) {
        const auto parts = plane(segments, false);
        b2.theory = lowestRoot([&](double w) { return bendingDeterminant(parts, w); }, guess2);
    }
    if (tw.available) tw.theory = lowestRoot([&](double w) { return torsionDeterminant(segments, w); }, guessT);

    result.quantities = {f1, f2, m2, m1, b1, b2, tw};
    for (VerifyQuantity& q : result.quantities) fillErrors(q);

    result.notes.push_back(std::to_string(segments.size()) + " segment(s), L = " + formatted(linkLength(segments), "%.6g") +
                           " m, clamped at rest (the scene's n, variant, base, gravity and loads are not used)");
    result.notes.push_back("statics: Timoshenko beam theory (bending + shear" + std::string(offset ? ", + the twist e*P" : "") +
                           "), exact per segment; 'division formula': the RFEM division's own exact answer");
    result.notes.push_back("frequencies: Timoshenko bending (shear, rotary inertia) and Saint-Venant torsion, exact "
                           "frequency equations by transfer matrices across the segments");
    for (const VerifyQuantity& q : result.quantities) {
        if (!q.available) result.notes.push_back(q.label + ": not available (" + q.why + ")");
        bool exact = q.available;
        for (double e : q.error) exact = exact && e <= kRoundOff;
        if (exact) result.notes.push_back(q.label + ": exact at every n (errors at round-off; not drawn)");
    }
    return result;
}

std::string verifyCsv(const VerifyResult& r) {
    std::ostringstream out;
    out << "n,quantity,unit,rfem,theory,relative_error,observed_order,division_formula,error_vs_division_formula\n";
    for (const VerifyQuantity& q : r.quantities)
        for (size_t k = 0; k < r.ns.size(); ++k) {
            out << r.ns[k] << ',' << q.key << ',' << q.unit << ',' << formatted(q.value[k], "%.15e") << ','
                << (q.available ? formatted(q.theory, "%.15e") : "") << ',' << formatted(q.error[k], "%.6e") << ','
                << formatted(q.order[k], "%.4f") << ',' << (q.hasDivisionFormula ? formatted(q.division[k], "%.15e") : "") << ','
                << (q.hasDivisionFormula ? formatted(q.divisionError[k], "%.3e") : "") << '\n';
        }
    return out.str();
}

std::string verifyTable(const VerifyResult& r) {
    std::ostringstream out;
    for (const std::string& note : r.notes) out << note << '\n';
    for (const VerifyQuantity& q : r.quantities) {
        out << '\n' << q.label << " [" << q.unit << "]";
        if (q.available) out << ": theory " << formatted(q.theory, "%.10e");
        else out << ": theory not available";
        out << '\n';
        out << "     n  rfem               rel. error   order" << (q.hasDivisionFormula ? "  vs division formula" : "") << '\n';
        for (size_t k = 0; k < r.ns.size(); ++k) {
            char line[160];
            std::snprintf(line, sizeof line, "  %4d  %-17s  %-11s  %-5s", r.ns[k], formatted(q.value[k], "%.10e").c_str(),
                          formatted(q.error[k], "%.3e").c_str(), formatted(q.order[k], "%.2f").c_str());
            out << line;
            if (q.hasDivisionFormula) out << "  " << formatted(q.divisionError[k], "%.1e");
            out << '\n';
        }
    }
    return out.str();
}

}  // namespace rfem::studies
