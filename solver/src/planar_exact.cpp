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
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "planar_exact.hpp"
#include "rotation_vector.hpp"
#include "time_memo.hpp"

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

InPlaneSde inPlaneSde(const SpringDampingElement& s, int normal) {
    const int along = normal == 1 ? 0 : 1;  // the {r} axis of a
    const double sg = normal == 1 ? 1.0 : -1.0;
    return {sg * s.etaL[along], s.etaL[2], sg * s.etaP[along], s.etaP[2], s.c[along], s.c[2], s.k[normal],
            s.dc[along], s.dc[2], s.dk[normal]};
}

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
        link.sde.push_back(inPlaneSde(div.springs[i - 1], normal));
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
    thread_local TimeMemo<InPlaneFrame> memo;
    return memo.at(model, t, [&](double at) { return inPlaneFrame(m.basePose(at), m.definition().gravity, normal); });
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

// One SDE's deformation d (a, b) and its first derivatives B = ∂(d_a, d_b, θ)/∂(u_l, φ_l, u_p, φ_p),
// u in (a, b); with δ = J(φ)δφ = δφ about n these are exact_spring_tangent.cpp's:
//   δd = R_lᵀ(δu_p − δu_l) + K Q η_p δφ_p − K A δφ_l,  A = d + η_l,  δθ = δφ_p − δφ_l,
// K = [[0, 1], [−1, 0]] (dR(φ)/dφ = K R(φ), R_lᵀ's derivative −K R_lᵀ)
struct InPlaneSdeGeometry {
    double da = 0.0, db = 0.0, Aa = 0.0, Ab = 0.0;  // d and A = d + η_l
    double cq = 1.0, sq = 0.0;                      // Q = R(φ_p − φ_l)
    double qea = 0.0, qeb = 0.0;                    // Q η_p
    Eigen::Matrix<double, 3, 6> B = Eigen::Matrix<double, 3, 6>::Zero();
};

InPlaneSdeGeometry sdeGeometry(const InPlaneSde& e, const InPlanePose& L, const InPlanePose& P) {
    InPlaneSdeGeometry g;
    const double Da = P.ua - L.ua + (P.cm1 * e.etaPa + P.s * e.etaPb) - (L.cm1 * e.etaLa + L.s * e.etaLb);
    const double Db = P.ub - L.ub + (-P.s * e.etaPa + P.cm1 * e.etaPb) - (-L.s * e.etaLa + L.cm1 * e.etaLb);
    g.da = L.c * Da - L.s * Db, g.db = L.s * Da + L.c * Db;
    g.Aa = g.da + e.etaLa, g.Ab = g.db + e.etaLb;
    g.cq = P.c * L.c + P.s * L.s, g.sq = P.s * L.c - P.c * L.s;
    g.qea = g.cq * e.etaPa + g.sq * e.etaPb, g.qeb = -g.sq * e.etaPa + g.cq * e.etaPb;
    g.B << -L.c, L.s, -g.Ab, L.c, -L.s, g.qeb,  //
        -L.s, -L.c, g.Aa, L.s, L.c, -g.qea,     //
        0.0, 0.0, -1.0, 0.0, 0.0, 1.0;
    return g;
}

// Adds the 6×6 matrices Kq, Kv of generalised forces on (a, b, φ) of l and p per (a, b, φ)
// and per rate, into the q̈ rows of the view's Jacobian, by 1/m and 1/I_n (state coordinate
// x = σ a: rows and columns of a times σ)
void scatterSdeBlocks(const LinkDivision& div, int normal, int k, Eigen::Matrix<double, 6, 6> Kq,
                      Eigen::Matrix<double, 6, 6> Kv, bool withRates, BlockJacobian& J) {
    if (normal == 0)
        for (int c : {0, 3}) Kq.row(c) *= -1.0, Kq.col(c) *= -1.0, Kv.row(c) *= -1.0, Kv.col(c) *= -1.0;
    for (int r = 0; r < 2; ++r) {
        const int rfe = k - 1 + r;  // 1..n, 0 the clamp
        if (rfe == 0) continue;
        const RigidElement& el = div.elements[rfe];
        const double inertia = normal == 1 ? el.h1 + el.h3 : el.h2 + el.h3;
        const double scale[3] = {1.0 / el.m, 1.0 / el.m, 1.0 / inertia};
        for (int c = 0; c < 2; ++c) {
            const int col = k - 1 + c;
            if (col == 0) continue;
            const int pr = (rfe - 1) / 2, pc = (col - 1) / 2;
            Eigen::Matrix<double, 12, 12>& to = pc == pr ? J.diag[pr] : pc < pr ? J.lower[pr] : J.upper[pr];
            const int row = 6 + 3 * ((rfe - 1) % 2), at = 3 * ((col - 1) % 2);
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    to(row + i, at + j) += scale[i] * Kq(3 * r + i, 3 * c + j);
                    if (withRates) to(row + i, 6 + at + j) += scale[i] * Kv(3 * r + i, 3 * c + j);
                }
        }
    }
}

}  // namespace

void Model::planarExactDerivative(int normalAxis, double t, const double* y, double* ydot) const {
    const InPlaneLink& link = cachedLink(instance_, normalAxis, def_, div_, loadElement_, hasDamping_);
    inPlaneRates(link, memoisedFrame(instance_, t, *this, normalAxis), y, ydot);
}

void Model::planarExactJacobian(int normalAxis, double t, const double* y, BlockJacobian& out) const {
    // Each SDE's generalised forces G = −Bᵀ s on (u_l, φ_l, u_p, φ_p), s = C e + D ė the stresses
    // of e = (d, θ), ė = B v exactly in the plane:
    //   ∂G/∂y = −Bᵀ C B − Σ_j s_j ∂²e_j/∂y² − B_dᵀ D_d ∂(B v)/∂y,  ∂G/∂v = −Bᵀ D B,
    // the second derivatives of d (θ is linear) from those of R_lᵀ and Q: ∂²d/∂φ_l² = −A,
    // ∂²d/∂φ_l∂φ_p = Q η_p, ∂²d/∂φ_p² = −Q η_p, ∂²d/∂φ_l∂u_l = K R_lᵀ = −∂²d/∂φ_l∂u_p.
    // The kinetic rows are linear in u and u̇; a load's moment arm turns with φ.
    const InPlaneLink& link = cachedLink(instance_, normalAxis, def_, div_, loadElement_, hasDamping_);
    const InPlaneFrame& frame = memoisedFrame(instance_, t, *this, normalAxis);
    const int n = link.n, blocks = (n + 1) / 2;
    using Block = Eigen::Matrix<double, 12, 12>;
    using Mat6 = Eigen::Matrix<double, 6, 6>;
    out.lower.assign(blocks, Block::Zero());
    out.diag.assign(blocks, Block::Zero());
    out.upper.assign(blocks, Block::Zero());
    out.rfesPerBlock = 2;
    for (int b = 0; b < blocks; ++b) out.diag[b].block<6, 6>(0, 6).setIdentity();  // q̇ = v (the phantom's too)
    thread_local std::vector<InPlanePose> pose;
    pose.assign(n + 1, InPlanePose{});
    for (int i = 0; i < n; ++i) pose[i + 1] = inPlanePose(y + offsetOf(i), link.sigma);
    for (int k = 1; k <= n; ++k) {
        const InPlaneSde& e = link.sde[k - 1];
        const InPlanePose &L = pose[k - 1], &P = pose[k];
        const InPlaneSdeGeometry g = sdeGeometry(e, L, P);
        const Eigen::Vector3d C(e.ca, e.cb, e.kn), D(e.dca, e.dcb, e.dkn);
        Eigen::Matrix<double, 6, 1> v;
        v << L.va, L.vb, L.w, P.va, P.vb, P.w;
        // the stresses on d (the moment's second derivatives vanish)
        double ta = e.ca * g.da, tb = e.cb * g.db;
        const Eigen::Vector3d rate = g.B * v;
        if (link.damped) ta += e.dca * rate[0], tb += e.dcb * rate[1];
        // K R_lᵀ = [[s, c], [−c, s]] and its transpose times t
        const double kr[2][2] = {{L.s, L.c}, {-L.c, L.s}};
        const double kta = kr[0][0] * ta + kr[1][0] * tb, ktb = kr[0][1] * ta + kr[1][1] * tb;
        Mat6 H = Mat6::Zero();  // Σ t_j ∂²d_j
        H(2, 2) = -(ta * g.Aa + tb * g.Ab);
        H(2, 5) = H(5, 2) = ta * g.qea + tb * g.qeb;
        H(5, 5) = -(ta * g.qea + tb * g.qeb);
        H(2, 0) = H(0, 2) = kta, H(2, 1) = H(1, 2) = ktb;
        H(2, 3) = H(3, 2) = -kta, H(2, 4) = H(4, 2) = -ktb;
        Mat6 Kq = -(g.B.transpose() * C.asDiagonal() * g.B) - H;
        Mat6 Kv = Mat6::Zero();
        if (link.damped) {
            // M = ∂(B v)/∂y, the d rows
            Eigen::Matrix<double, 2, 6> M = Eigen::Matrix<double, 2, 6>::Zero();
            const double dva = v[3] - v[0], dvb = v[4] - v[1];
            for (int m = 0; m < 2; ++m) {
                M(0, m) = kr[0][m] * L.w, M(1, m) = kr[1][m] * L.w;
                M(0, 3 + m) = -M(0, m), M(1, 3 + m) = -M(1, m);
            }
            M(0, 2) = -g.Aa * L.w + g.qea * P.w - (kr[0][0] * dva + kr[0][1] * dvb);
            M(1, 2) = -g.Ab * L.w + g.qeb * P.w - (kr[1][0] * dva + kr[1][1] * dvb);
            M(0, 5) = g.qea * (L.w - P.w), M(1, 5) = g.qeb * (L.w - P.w);
            const Eigen::Matrix<double, 2, 6> Bd = g.B.topRows<2>();
            Kq -= Bd.transpose() * Eigen::Vector2d(e.dca, e.dcb).asDiagonal() * M;
            Kv = -(g.B.transpose() * D.asDiagonal() * g.B);
        }
        scatterSdeBlocks(div_, normalAxis, k, Kq, Kv, link.damped, out);
    }
    // the kinetic rows, Rayleigh's α and the loads' turning moment arms, per RFE
    const double w = frame.omega, wd = frame.omegaDot, alpha = link.alpha, sg = link.sigma;
    for (int i = 0; i < n; ++i) {
        Block& D = out.diag[i / 2];
        const int q = 3 * (i % 2), row = 6 + q;
        // ẍ_a = … − ω̇ x_b + ω² x_a − 2ω v_b − α v_a, ẍ_b = … + ω̇ x_a + ω² x_b + 2ω v_a − α v_b,
        // in the state's x = σ a
        D(row, q) += w * w, D(row, q + 1) += -wd * sg, D(row, 6 + q + 1) += -2.0 * w * sg, D(row, 6 + q) += -alpha;
        D(row + 1, q) += wd * sg, D(row + 1, q + 1) += w * w, D(row + 1, 6 + q) += 2.0 * w * sg, D(row + 1, 6 + q + 1) += -alpha;
        D(row + 2, 6 + q + 2) += -alpha;
    }
    for (const InPlaneLink::Load& load : link.loads) {
        const InPlanePose& p = pose[load.rfe + 1];
        const int i = load.rfe, q = 3 * (i % 2);
        out.diag[i / 2](6 + q + 2, q + 2) += load.arm * (-p.s * load.fa - p.c * load.fb) / link.inertia[i];
    }
}

void addPlanarExactSpringTangent(const Model& view, const double* y, double sign, BlockJacobian& J) {
    // exact_spring_tangent.cpp's Bᵀ diag(c, k) B (and diag(dc, dk) on the rates) of every SDE in
    // the plane (sdeGeometry's B), to q̈ by 1/m and 1/I_n
    const int normal = view.planarNormal();
    const double sigma = normal == 1 ? 1.0 : -1.0;
    const LinkDivision& div = view.division();
    const int n = div.n;
    thread_local std::vector<InPlanePose> pose;
    pose.assign(n + 1, InPlanePose{});
    for (int i = 0; i < n; ++i) pose[i + 1] = inPlanePose(y + offsetOf(i), sigma);
    using Mat6 = Eigen::Matrix<double, 6, 6>;
    for (int k = 1; k <= n; ++k) {
        const InPlaneSde e = inPlaneSde(div.springs[k - 1], normal);
        const InPlaneSdeGeometry g = sdeGeometry(e, pose[k - 1], pose[k]);
        const Eigen::Vector3d C(e.ca, e.cb, e.kn), D(e.dca, e.dcb, e.dkn);
        const bool damped = !D.isZero(0.0);
        const Mat6 Kq = -sign * (g.B.transpose() * C.asDiagonal() * g.B);
        const Mat6 Kv = damped ? Mat6(-sign * (g.B.transpose() * D.asDiagonal() * g.B)) : Mat6(Mat6::Zero());
        scatterSdeBlocks(div, normal, k, Kq, Kv, damped, J);
    }
}

Energies Model::planarExactEnergies(double t, const double* y, int normalAxis) const {
    // exactEnergies on a full state (12n) whose out-of-plane entries are zero: per RFE the
    // rotation about n (one sine and cosine), per SDE d and θ in the plane (sdeGeometry);
    // SDE points off the plane: the general formula
    const int along = normalAxis == 1 ? 0 : 1;
    for (const SpringDampingElement& sde : div_.springs)
        if (sde.etaL[normalAxis] != 0.0 || sde.etaP[normalAxis] != 0.0) return energies(t, y);
    const double sigma = normalAxis == 1 ? 1.0 : -1.0;
    const BasePose b = basePose(t);
    const Eigen::Matrix3d R0 = b.A0.topLeftCorner<3, 3>(), Rd = b.A0dot.topLeftCorner<3, 3>();
    const Eigen::Vector3d omega = vee(R0.transpose() * Rd), velocity = R0.transpose() * b.A0dot.topRightCorner<3, 1>();
    // the RFE's pose and rates in the reduced layout [a, b, φ, ȧ, ḃ, φ̇] of inPlanePose
    auto poseOf = [&](int i) {
        if (i == 0) return InPlanePose{};
        const double* q = y + 12 * (i - 1);
        const double packed[9] = {q[along], q[2], q[3 + normalAxis], 0.0, 0.0, 0.0, q[6 + along], q[8], q[9 + normalAxis]};
        return inPlanePose(packed, sigma);
    };
    Energies e;
    InPlanePose last;
    for (int i = 0; i <= div_.n; ++i) {
        const RigidElement& el = div_.elements[i];
        const InPlanePose p = poseOf(i);
        // v_abs = v_O + Ω × x + ẋ in {r} axes, x = u + (0, 0, x3c): u and ẋ along a (= σ axis
        // `along`) and axis 3
        Eigen::Vector3d x = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
        x[along] = sigma * p.ua, x[2] = p.ub + el.x3c;
        v[along] = sigma * p.va, v[2] = p.vb;
        const Eigen::Vector3d vAbs = velocity + omega.cross(x) + v;
        // a = RᵀΩ + w n, R the rotation by φ about n: in the basis (a, n, b) Rᵀ(Ω_a, Ω_n, Ω_b) =
        // (c Ω_a − s Ω_b, Ω_n, s Ω_a + c Ω_b)
        const double oa = sigma * omega[along], ob = omega[2];
        Eigen::Vector3d a = Eigen::Vector3d::Zero();  // body axes, in {r}'s order
        a[normalAxis] = omega[normalAxis] + p.w;
        a[along] = sigma * (p.c * oa - p.s * ob);
        a[2] = p.s * oa + p.c * ob;
        const Eigen::Vector3d inertia(el.h2 + el.h3, el.h1 + el.h3, el.h1 + el.h2);
        e.kinetic += 0.5 * el.m * vAbs.squaredNorm() + 0.5 * a.dot(inertia.cwiseProduct(a));
        if (i > 0) {
            const InPlaneSde s = inPlaneSde(div_.springs[i - 1], normalAxis);
            const InPlaneSdeGeometry g = sdeGeometry(s, last, p);
            const double phiL = i > 1 ? y[12 * (i - 2) + 3 + normalAxis] : 0.0, phiP = y[12 * (i - 1) + 3 + normalAxis];
            const double theta = relativeAngle(phiP - phiL);
            e.elastic += 0.5 * (s.ca * g.da * g.da + s.cb * g.db * g.db + s.kn * theta * theta);
        }
        last = p;
    }
    return e;
}

}  // namespace rfem
