// The exact variant on a planar view (model.coordinates = "planar"): its equations written in
// the plane itself, 3 coordinates per RFE, instead of the full 6-per-RFE equations evaluated on
// an embedded state (planar_reduction.cpp's general path).
//
// In the plane normal to axis n of {r} every rotation is about n: R_i = exp(φ_i [n]×) with φ_i
// the in-plane entry of the rotation vector, so J(φ) n = n, J̇ φ̇ = 0 and Euler's equations reduce
// to I_n (φ̈ + Ω̇) = τ (the absolute angular velocity lies along a principal axis). An SDE's
// relative rotation Q = R_lᵀR_p is exp((φ_p − φ_l)[n]×): its rotation vector is the angle
// difference wrapped to (−π, π], and so are its X-Y-Z Euler angles (plane normal to axis 1: θ1;
// axis 2: θ2, where they equal the difference for |φ_p − φ_l| < π/2, beyond which the full
// model's Euler angles jump to θ1 = θ3 = π); both measures' rate maps E⁻¹ leave n unchanged,
// so the spring's moment is k_n θ and its damper's dk_n (φ̇_p − φ̇_l).
//
// Vectors in the plane are written in the basis (a, b) of the right-handed triple (a, n, b),
// b = axis 3: a = axis 1 for n = axis 2, a = −axis 2 for n = axis 1, so that one rotation
// R(φ): (a, b) → (c a + s b, −s a + c b) serves both planes.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "planar_exact.hpp"

namespace rfem {
namespace {

// The motion of {r} as the plane sees it: the angular velocity and acceleration about n and the
// origin's acceleration (a, b), in {r} axes; gravity in {r} axes too (a, b)
struct InPlaneFrame {
    double omega = 0.0, omegaDot = 0.0, accA = 0.0, accB = 0.0, gravA = 0.0, gravB = 0.0;
};

// What one RFE's equations read of its state
struct InPlanePose {
    double ua = 0.0, ub = 0.0;     // centre displacement [m]
    double c = 1.0, s = 0.0;       // cos φ, sin φ
    double cm1 = 0.0;              // cos φ − 1 with its digits (small φ)
    double va = 0.0, vb = 0.0, w = 0.0;  // rates [m/s, rad/s]
};

// The RFE's [a, b, φ] and rates sit at `at` and at + 6 of the reduced state (kept order: the
// translation along a, along axis 3, the rotation); σ = +1 for n = axis 2, −1 for n = axis 1
InPlanePose inPlanePose(const double* q, double sigma) {
    InPlanePose p;
    p.ua = sigma * q[0], p.ub = q[1];
    p.c = std::cos(q[2]), p.s = std::sin(q[2]);
    // 1 − cos = sin²/(1 + cos) where cos > 0 (no cancellation), directly elsewhere
    p.cm1 = p.c > 0.0 ? -p.s * p.s / (1.0 + p.c) : p.c - 1.0;
    p.va = sigma * q[6], p.vb = q[7], p.w = q[8];
    return p;
}

// The relative rotation of an SDE as the full model measures it (see the head of the file)
double relativeAngle(double difference) {
    if (std::abs(difference) <= M_PI) return difference;
    return std::remainder(difference, 2.0 * M_PI);
}

struct InPlaneSde {
    double etaLa, etaLb, etaPa, etaPb;  // SDE point on l and on p
    double ca, cb, kn;                  // springs: d_a, d_b, θ
    double dca, dcb, dkn;               // dampers
};

// Everything the in-plane equations read of the link, taken once per view
struct InPlaneLink {
    int n = 0, normal = 1;
    double sigma = 1.0;
    std::vector<double> mass, x3c, inertia;  // per RFE 1..n at 0..n−1; inertia about n
    std::vector<InPlaneSde> sde;             // SDE i (before RFE i) at i − 1
    struct Load {
        int rfe;                     // 0..n−1
        double arm, fa, fb, moment;  // arm along axis 3 from the mass centre
    };
    std::vector<Load> loads;
    double alpha = 0.0;
    bool damped = false;
};

InPlaneLink inPlaneLink(const ModelDefinition& def, const LinkDivision& div, const std::vector<int>& loadElement,
                        bool damped, int normal) {
    InPlaneLink link;
    link.n = div.n;
    link.normal = normal;
    link.sigma = normal == 1 ? 1.0 : -1.0;
    const int along = normal == 1 ? 0 : 1;  // the {r} axis of a
    const double sg = link.sigma;
    for (int i = 1; i <= div.n; ++i) {
        const RigidElement& el = div.elements[i];
        link.mass.push_back(el.m);
        link.x3c.push_back(el.x3c);
        link.inertia.push_back(normal == 1 ? el.h1 + el.h3 : el.h2 + el.h3);
        const SpringDampingElement& s = div.springs[i - 1];
        link.sde.push_back({sg * s.etaL[along], s.etaL[2], sg * s.etaP[along], s.etaP[2], s.c[along], s.c[2], s.k[normal],
                            s.dc[along], s.dc[2], s.dk[normal]});
    }
    for (size_t k = 0; k < def.loads.size(); ++k) {
        const int i = loadElement[k];
        if (i == 0) continue;  // carried by the clamp
        const PointLoad& load = def.loads[k];
        link.loads.push_back({i - 1, load.x3 - div.elements[i].x3c, sg * load.force[along], load.force[2], load.moment[normal]});
    }
    link.alpha = def.rayleigh.alpha;
    link.damped = damped;
    return link;
}

// the reduced state's offset of RFE i (0..n−1): two RFEs per 12-block (planar_reduction.cpp)
inline int offsetOf(int i) { return 12 * (i >> 1) + 3 * (i & 1); }

// ẏ of the reduced state at frame motion `frame`
void inPlaneRates(const InPlaneLink& link, const InPlaneFrame& frame, const double* y, double* ydot) {
    const int n = link.n;
    thread_local std::vector<InPlanePose> pose;
    thread_local std::vector<double> force;  // per RFE: f_a, f_b, τ_n
    pose.assign(n + 1, InPlanePose{});       // [0]: the clamp
    force.assign(3 * n, 0.0);
    for (int i = 0; i < n; ++i) pose[i + 1] = inPlanePose(y + offsetOf(i), link.sigma);
    for (const InPlaneLink::Load& load : link.loads) {
        const InPlanePose& p = pose[load.rfe + 1];
        double* f = force.data() + 3 * load.rfe;
        f[0] += load.fa, f[1] += load.fb;
        // Rᵀ M + η × Rᵀ F about n, η = arm along b: η_b (RᵀF)_a
        f[2] += load.moment + load.arm * (p.c * load.fa - p.s * load.fb);
    }
    for (int k = 1; k <= n; ++k) {
        const InPlaneSde& e = link.sde[k - 1];
        const InPlanePose &L = pose[k - 1], &P = pose[k];
        // D = u_p − u_l + (R_p − I)η_p − (R_l − I)η_l, d = R_lᵀ D
        const double Da = P.ua - L.ua + (P.cm1 * e.etaPa + P.s * e.etaPb) - (L.cm1 * e.etaLa + L.s * e.etaLb);
        const double Db = P.ub - L.ub + (-P.s * e.etaPa + P.cm1 * e.etaPb) - (-L.s * e.etaLa + L.cm1 * e.etaLb);
        const double da = L.c * Da - L.s * Db, db = L.s * Da + L.c * Db;
        // Q = R(φ_p − φ_l)
        const double cq = P.c * L.c + P.s * L.s, sq = P.s * L.c - P.c * L.s;
        const double phiL = k > 1 ? y[offsetOf(k - 2) + 2] : 0.0, phiP = y[offsetOf(k - 1) + 2];
        double rot = e.kn * relativeAngle(phiP - phiL);
        double ta = e.ca * da, tb = e.cb * db;
        const double Aa = da + e.etaLa, Ab = db + e.etaLb;  // d + η_l
        if (link.damped) {
            // ḋ = R_lᵀ(v_p − v_l) + Q (w_p n × η_p) + (d + η_l) × w_l n
            const double dva = P.va - L.va, dvb = P.vb - L.vb;
            const double xa = P.w * e.etaPb, xb = -P.w * e.etaPa;  // w_p n × η_p
            const double rateA = (L.c * dva - L.s * dvb) + (cq * xa + sq * xb) - L.w * Ab;
            const double rateB = (L.s * dva + L.c * dvb) + (-sq * xa + cq * xb) + L.w * Aa;
            rot += e.dkn * (P.w - L.w);
            ta += e.dca * rateA, tb += e.dcb * rateB;
        }
        // the force on p is −R_l t; torques about n: on p −(rot + (η_p × Qᵀt)_n), on l
        // rot + ((d + η_l) × t)_n, with (u × w)_n = u_b w_a − u_a w_b
        const double fa = L.c * ta + L.s * tb, fb = -L.s * ta + L.c * tb;
        const double ga = cq * ta - sq * tb, gb = sq * ta + cq * tb;  // Qᵀ t
        double* onP = force.data() + 3 * (k - 1);
        onP[0] -= fa, onP[1] -= fb;
        onP[2] -= rot + (e.etaPb * ga - e.etaPa * gb);
        if (k > 1) {
            double* onL = force.data() + 3 * (k - 2);
            onL[0] += fa, onL[1] += fb;
            onL[2] += rot + (Ab * ta - Aa * tb);
        }
    }
    const double w = frame.omega, wd = frame.omegaDot;
    for (int i = 0; i < n; ++i) {
        const InPlanePose& p = pose[i + 1];
        const double m = link.mass[i];
        const double* f = force.data() + 3 * i;
        double fa = f[0] + m * frame.gravA, fb = f[1] + m * frame.gravB;
        double tau = f[2];
        if (link.alpha != 0.0) fa -= link.alpha * m * p.va, fb -= link.alpha * m * p.vb, tau -= link.alpha * link.inertia[i] * p.w;
        // ẍ = f/m − a_O − Ω̇ × x − Ω × (Ω × x) − 2Ω × ẋ with Ω = ω n, x = u + (0, x3c)
        const double xa = p.ua, xb = p.ub + link.x3c[i];
        const double acca = fa / m - frame.accA - wd * xb + w * w * xa - 2.0 * w * p.vb;
        const double accb = fb / m - frame.accB + wd * xa + w * w * xb + 2.0 * w * p.va;
        double* out = ydot + offsetOf(i);
        const double* q = y + offsetOf(i);
        for (int j = 0; j < 3; ++j) out[j] = q[6 + j];
        out[6] = link.sigma * acca;
        out[7] = accb;
        out[8] = tau / link.inertia[i] - wd;
    }
    if (n % 2 == 1) {  // the phantom at rest
        double* out = ydot + 12 * (n / 2) + 3;
        for (int j = 0; j < 3; ++j) out[j] = 0.0, out[6 + j] = 0.0;
    }
}

Eigen::Vector3d vee(const Eigen::Matrix3d& S) { return 0.5 * Eigen::Vector3d(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1)); }

InPlaneFrame inPlaneFrame(const BasePose& b, const Eigen::Vector3d& gravity, int normal) {
    // Ω and Ω̇ as exact_dynamics.cpp's frame motion: [Ω]× = R0ᵀṘ0, Ω̇ from its derivative
    const Eigen::Matrix3d R0 = b.A0.topLeftCorner<3, 3>();
    const Eigen::Matrix3d Rd = b.A0dot.topLeftCorner<3, 3>(), Rdd = b.A0ddot.topLeftCorner<3, 3>();
    const Eigen::Vector3d omega = vee(R0.transpose() * Rd), omegaDot = vee(Rd.transpose() * Rd + R0.transpose() * Rdd);
    const Eigen::Vector3d acc = R0.transpose() * b.A0ddot.topRightCorner<3, 1>(), g = R0.transpose() * gravity;
    const int along = normal == 1 ? 0 : 1;
    const double sigma = normal == 1 ? 1.0 : -1.0;
    return {omega[normal], omegaDot[normal], sigma * acc[along], acc[2], sigma * g[along], g[2]};
}

// The last few times' frames of one model, per thread: a collocation step evaluates the
// right-hand side at the same stage times in every Newton iteration
const InPlaneFrame& memoisedFrame(std::uint64_t model, double t, const Model& m, int normal) {
    constexpr int kSlots = 4;
    thread_local std::uint64_t models[kSlots] = {};
    thread_local double times[kSlots] = {};
    thread_local InPlaneFrame frames[kSlots];
    thread_local int next = 0;
    for (int k = 0; k < kSlots; ++k)
        if (models[k] == model && times[k] == t) return frames[k];
    next = (next + 1) % kSlots;
    models[next] = model, times[next] = t;
    frames[next] = inPlaneFrame(m.basePose(t), m.definition().gravity, normal);
    return frames[next];
}

// the link of this view, per thread and model (built once, not per call)
const InPlaneLink& cachedLink(std::uint64_t model, int normal, const ModelDefinition& def, const LinkDivision& div,
                              const std::vector<int>& loadElement, bool damped) {
    thread_local std::uint64_t builtFor = 0;
    thread_local int builtNormal = -1;
    thread_local InPlaneLink link;
    if (builtFor != model || builtNormal != normal) {
        link = inPlaneLink(def, div, loadElement, damped, normal);
        builtFor = model, builtNormal = normal;
    }
    return link;
}

}  // namespace

void Model::planarExactDerivative(int normalAxis, double t, const double* y, double* ydot) const {
    const InPlaneLink& link = cachedLink(instance_, normalAxis, def_, div_, loadElement_, hasDamping_);
    inPlaneRates(link, memoisedFrame(instance_, t, *this, normalAxis), y, ydot);
}

void Model::planarExactJacobian(int normalAxis, double t, const double* y, BlockJacobian& out) const {
    // central difference quotients of the in-plane right-hand side, coloured: RFEs three apart
    // never share a row (RFE i's rates read RFEs i − 1..i + 1 only), so the six columns of every
    // third RFE are perturbed at once: 36 right-hand sides for any n
    const InPlaneLink& link = cachedLink(instance_, normalAxis, def_, div_, loadElement_, hasDamping_);
    const InPlaneFrame frame = memoisedFrame(instance_, t, *this, normalAxis);
    const int n = link.n, blocks = (n + 1) / 2;
    const size_t size = 12 * static_cast<size_t>(blocks);
    using Block = Eigen::Matrix<double, 12, 12>;
    out.lower.assign(blocks, Block::Zero());
    out.diag.assign(blocks, Block::Zero());
    out.upper.assign(blocks, Block::Zero());
    out.rfesPerBlock = 2;
    for (int b = 0; b < blocks; ++b) out.diag[b].block<6, 6>(0, 6).setIdentity();  // q̇ = v (the phantom's too)
    thread_local std::vector<double> yp, ym, fp, fm, step;
    yp.assign(y, y + size), ym.assign(y, y + size);
    fp.assign(size, 0.0), fm.assign(size, 0.0), step.assign(static_cast<size_t>(n), 0.0);
    const double base = std::cbrt(std::numeric_limits<double>::epsilon());
    auto column = [](int j) { return j < 3 ? j : 3 + j; };  // q_j at j, q̇_j at 6 + j − 3
    for (int colour = 0; colour < std::min(3, n); ++colour)
        for (int j = 0; j < 6; ++j) {
            for (int i = colour; i < n; i += 3) {
                const size_t at = static_cast<size_t>(offsetOf(i) + column(j));
                step[i] = base * std::max(1.0, std::abs(y[at]));
                yp[at] = y[at] + step[i], ym[at] = y[at] - step[i];
            }
            inPlaneRates(link, frame, yp.data(), fp.data());
            inPlaneRates(link, frame, ym.data(), fm.data());
            for (int i = colour; i < n; i += 3) {
                const size_t at = static_cast<size_t>(offsetOf(i) + column(j));
                yp[at] = ym[at] = y[at];
                const double h = (yp[at] + step[i]) - (ym[at] - step[i]);  // the representable 2h
                // rows of RFEs i − 1..i + 1: their q̈ at offsetOf(r) + 6
                for (int r = std::max(0, i - 1); r <= std::min(n - 1, i + 1); ++r) {
                    const int pr = r / 2, pc = i / 2;
                    Block& to = pc == pr ? out.diag[pr] : pc < pr ? out.lower[pr] : out.upper[pr];
                    const int row = 6 + 3 * (r % 2), col = 3 * (i % 2) + (j < 3 ? j : 3 + j);
                    const size_t from = static_cast<size_t>(offsetOf(r) + 6);
                    for (int k = 0; k < 3; ++k) to(row + k, col) = (fp[from + k] - fm[from + k]) / h;
                }
            }
        }
}

void addPlanarExactSpringTangent(const Model& view, const double* y, double sign, BlockJacobian& J) {
    // exact_spring_tangent.cpp's B of one SDE in the plane, columns (u_l, φ_l, u_p, φ_p) with
    // (a, b) for u (δ = J(φ) δφ = δφ about n):
    //   δd = R_lᵀ(δu_p − δu_l) + Q (η_p,b, −η_p,a) δφ_p + (−A_b, A_a) δφ_l,  A = d + η_l,
    //   δθ = δφ_p − δφ_l;
    // −Bᵀ diag(c_a, c_b, k_n) B (and diag(dc_a, dc_b, dk_n) on the rates) to q̈ by 1/m, 1/I_n
    const int normal = view.planarNormal();
    const double sigma = normal == 1 ? 1.0 : -1.0;
    const int along = normal == 1 ? 0 : 1;
    const LinkDivision& div = view.division();
    const int n = div.n;
    thread_local std::vector<InPlanePose> pose;
    pose.assign(n + 1, InPlanePose{});
    for (int i = 0; i < n; ++i) pose[i + 1] = inPlanePose(y + offsetOf(i), sigma);
    using Mat36 = Eigen::Matrix<double, 3, 6>;
    using Mat66 = Eigen::Matrix<double, 6, 6>;
    for (int k = 1; k <= n; ++k) {
        const SpringDampingElement& sde = div.springs[k - 1];
        const double etaLa = sigma * sde.etaL[along], etaLb = sde.etaL[2];
        const double etaPa = sigma * sde.etaP[along], etaPb = sde.etaP[2];
        const InPlanePose &L = pose[k - 1], &P = pose[k];
        const double Da = P.ua - L.ua + (P.cm1 * etaPa + P.s * etaPb) - (L.cm1 * etaLa + L.s * etaLb);
        const double Db = P.ub - L.ub + (-P.s * etaPa + P.cm1 * etaPb) - (-L.s * etaLa + L.cm1 * etaLb);
        const double Aa = L.c * Da - L.s * Db + etaLa, Ab = L.s * Da + L.c * Db + etaLb;
        const double cq = P.c * L.c + P.s * L.s, sq = P.s * L.c - P.c * L.s;
        Mat36 B = Mat36::Zero();
        B << -L.c, L.s, -Ab, L.c, -L.s, cq * etaPb - sq * etaPa,  //
            -L.s, -L.c, Aa, L.s, L.c, -sq * etaPb - cq * etaPa,   //
            0.0, 0.0, -1.0, 0.0, 0.0, 1.0;
        // to the state's coordinates: a = σ x
        for (int c : {0, 3}) B.col(c) *= sigma;
        const Eigen::Vector3d stiffness(sde.c[along], sde.c[2], sde.k[normal]);
        const Eigen::Vector3d damping(sde.dc[along], sde.dc[2], sde.dk[normal]);
        auto scatter = [&](const Mat66& K, int column0) {
            for (int r = 0; r < 2; ++r) {
                const int rfe = k - 1 + r;  // 1..n, 0 the clamp
                if (rfe == 0) continue;
                const RigidElement& el = div.elements[rfe];
                const double inertia = normal == 1 ? el.h1 + el.h3 : el.h2 + el.h3;
                const double scale[3] = {sign / el.m, sign / el.m, sign / inertia};
                for (int c = 0; c < 2; ++c) {
                    const int col = k - 1 + c;
                    if (col == 0) continue;
                    const int pr = (rfe - 1) / 2, pc = (col - 1) / 2;
                    Eigen::Matrix<double, 12, 12>& to = pc == pr ? J.diag[pr] : pc < pr ? J.lower[pr] : J.upper[pr];
                    const int row = 6 + 3 * ((rfe - 1) % 2), at = column0 + 3 * ((col - 1) % 2);
                    for (int i = 0; i < 3; ++i)
                        for (int j = 0; j < 3; ++j) to(row + i, at + j) -= scale[i] * K(3 * r + i, 3 * c + j);
                }
            }
        };
        scatter(B.transpose() * stiffness.asDiagonal() * B, 0);
        if (!damping.isZero(0.0)) scatter(B.transpose() * damping.asDiagonal() * B, 6);
    }
}

}  // namespace rfem
