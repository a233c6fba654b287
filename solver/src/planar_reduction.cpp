// model.coordinates = "planar": the model on the in-plane coordinates only (Model::planarView).
// Where planarMotion() holds, the out-of-plane coordinates stay zero, so the reduced state is
// embedded into the full one, the full equations are evaluated and their in-plane rows kept:
// exact for every variant, with the variants' own code untouched (the small-angle variants in
// the plane normal to axis 2 have an in-plane assembly of their own, the exact variant in either
// plane its in-plane equations, planar_exact.cpp). Two RFEs share a 12-block
// of the reduced state, so that every method's block-tridiagonal interfaces apply on half as
// many blocks; the Newton systems solve such Jacobians (rfesPerBlock = 2) on 3×3 blocks per RFE
// (in_plane_newton_system.hpp).
#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <stdexcept>

#include "rfem/model.hpp"
#include "packet_pair.hpp"
#include "scratch_buffer.hpp"

namespace rfem {

struct Model::PlanarPacking {
    std::shared_ptr<const Model> full;  // the same link on all coordinates
    std::array<int, 3> kept{};           // in-plane components of q_i (0..5)
    int n = 0;                           // RFEs
    int blocks = 0;                      // ⌈n/2⌉
    std::vector<int> index;              // fullIndex of every reduced state, precomputed
    long id = 0;                         // unique per view, for the per-thread zeroed buffer
    bool lean = false;                   // the in-plane assembly applies (planarSmallAngleDerivative)
    bool exact = false;                  // the exact variant's in-plane equations apply (planar_exact.cpp)
    int normal = 1;                      // the plane's normal axis of {r} (0 or 1)
    // what the in-plane assembly reads of RFE i and of SDE i (before it), one array per field
    // over 2 ⌈n/2⌉ RFEs (an odd n's phantom: unit masses, no springs), read two RFEs at a time:
    // m, x3c, h1, h3, rotary = h1 + h3 (the inertia about axis 2); SDE i's η3 on RFE i − 1 and
    // on RFE i, its stiffnesses c1, c3, k2 and its dampers
    enum Field { M, X3c, H1, H3, Rotary, Zl, Zp, C1, C3, K2, Dc1, Dc3, Dk2, Fields };
    std::vector<double> packed[Fields];

    // the full state index of slot s (0..11) of block b, or −1 for the phantom RFE
    int fullIndex(int b, int s) const {
        const int half = s < 6 ? 0 : 6, within = s % 6;
        const int rfe = 2 * b + within / 3;
        if (rfe >= n) return -1;
        return 12 * rfe + half + kept[within % 3];
    }
};

Model Model::planarView(int normalAxis) const {
    if (normalAxis != 0 && normalAxis != 1)
        throw std::invalid_argument("planarView: the plane's normal must be axis 1 or 2 of {r} (0 or 1)");
    if (planar_) throw std::invalid_argument("planarView: already a planar view");
    Model view = *this;
    auto packing = std::make_shared<PlanarPacking>();
    packing->full = std::make_shared<const Model>(*this);
    // normal axis 2: x1, x3, φ2 move; normal axis 1: x2, x3, φ1
    packing->kept = normalAxis == 1 ? std::array<int, 3>{0, 2, 4} : std::array<int, 3>{1, 2, 3};
    packing->n = div_.n;
    packing->blocks = (div_.n + 1) / 2;
    static std::atomic<long> views{0};
    packing->id = ++views;
    for (int b = 0; b < packing->blocks; ++b)
        for (int s = 0; s < 12; ++s) packing->index.push_back(packing->fullIndex(b, s));
    // the small-angle variants in the plane normal to axis 2 with SDE points on the axis (e = 0,
    // as the condition asks there) have the in-plane assembly of their own
    bool onAxis = true;
    for (const SpringDampingElement& sde : div_.springs)
        onAxis = onAxis && sde.etaL[0] == 0.0 && sde.etaL[1] == 0.0 && sde.etaP[0] == 0.0 && sde.etaP[1] == 0.0;
    packing->lean = normalAxis == 1 && onAxis && def_.variant != Variant::Exact && def_.variant != Variant::Rigid;
    // the exact variant in either plane, with SDE points in the plane
    bool inPlanePoints = true;
    for (const SpringDampingElement& sde : div_.springs)
        inPlanePoints = inPlanePoints && sde.etaL[normalAxis] == 0.0 && sde.etaP[normalAxis] == 0.0;
    packing->exact = def_.variant == Variant::Exact && inPlanePoints && div_.n > 0;
    packing->normal = normalAxis;
    for (auto& field : packing->packed) field.assign(2 * static_cast<size_t>(packing->blocks), 0.0);
    if (div_.n % 2 == 1) packing->packed[PlanarPacking::M].back() = packing->packed[PlanarPacking::Rotary].back() = 1.0;
    for (int i = 0; i < div_.n; ++i) {
        const RigidElement& el = div_.elements[i + 1];
        const SpringDampingElement& sde = div_.springs[i];
        const double values[PlanarPacking::Fields] = {el.m,       el.x3c,     el.h1,     el.h3,     el.h1 + el.h3,
                                                       sde.etaL[2], sde.etaP[2], sde.c[0],  sde.c[2],  sde.k[1],
                                                       sde.dc[0],  sde.dc[2],  sde.dk[1]};
        for (int f = 0; f < PlanarPacking::Fields; ++f) packing->packed[f][static_cast<size_t>(i)] = values[f];
    }
    view.planarDofs_ = 6 * packing->blocks;
    view.planar_ = std::move(packing);
    return view;
}

namespace {

// writes the in-plane entries of `full` only: its out-of-plane ones must be zero already
void writeInPlane(const std::vector<int>& index, const double* reduced, double* full) {
    for (size_t r = 0; r < index.size(); ++r)
        if (index[r] >= 0) full[index[r]] = reduced[r];
}

}  // namespace

int Model::planarNormal() const { return planar_->normal; }

void Model::embedPlanar(const double* reduced, double* full) const {
    std::fill(full, full + 12 * planar_->n, 0.0);
    writeInPlane(planar_->index, reduced, full);
}

namespace {

// pair by pair of RFEs (every output sample of a planar run does this): RFE i's [q, q̇] sit at
// 12⌊i/2⌋ + 3(i mod 2) and 6 further; the kept components known at compile time
template <int k0, int k1, int k2>
void scatterRfes(int n, const double* reduced, double* full) {
    auto rfe = [](const double* from, double* to) {
        to[k0] = from[0], to[k1] = from[1], to[k2] = from[2];
        to[6 + k0] = from[6], to[6 + k1] = from[7], to[6 + k2] = from[8];
    };
    for (int b = 0; b < n / 2; ++b) {
        rfe(reduced + 12 * b, full + 24 * b);
        rfe(reduced + 12 * b + 3, full + 24 * b + 12);
    }
    if (n % 2 == 1) rfe(reduced + 12 * (n / 2), full + 12 * (n - 1));
}

}  // namespace

void Model::scatterPlanar(const double* reduced, double* full) const {
    if (planar_->kept[0] == 0) scatterRfes<0, 2, 4>(planar_->n, reduced, full);
    else scatterRfes<1, 2, 3>(planar_->n, reduced, full);
}

void Model::projectPlanar(const double* full, double* reduced) const {
    const std::vector<int>& index = planar_->index;
    for (size_t r = 0; r < index.size(); ++r) reduced[r] = index[r] >= 0 ? full[index[r]] : 0.0;
}

void Model::planarStateDerivative(double t, const double* y, double* ydot) const {
    if (planar_->lean) return planarSmallAngleDerivative(t, y, ydot);
    if (planar_->exact) return planarExactDerivative(planar_->normal, t, y, ydot);
    const size_t size = 12 * static_cast<size_t>(planar_->n);
    std::vector<double>& work = scratchBuffer(ScratchSlot::PlanarStates, 2 * size);
    // the out-of-plane entries of the full state are zeroed once per thread and view (nothing
    // else writes this slot), so that each call writes only the in-plane ones
    thread_local long zeroedFor = 0;
    if (zeroedFor != planar_->id) {
        std::fill(work.begin(), work.begin() + static_cast<std::ptrdiff_t>(size), 0.0);
        zeroedFor = planar_->id;
    }
    writeInPlane(planar_->index, y, work.data());
    planar_->full->stateDerivative(t, work.data(), work.data() + size);
    projectPlanar(work.data() + size, ydot);
}

// The forces of one SDE of (32)–(35) in the plane normal to axis 2, on [x1, x3, φ2] of l and p,
// for SDE points on the link's axis (η = (0, 0, η3)): with φ = (0, φ2, 0), φ × η = (φ2 η3, 0, 0),
// the J0ᵀ part η × s has only its axis-2 component η3 s1, and Ω's J1(φ)ᵀ s only −φ2 η3 s3
// there (sdeForce with the out-of-plane entries zero, written out in the loop below).
void Model::planarSmallAngleDerivative(double t, const double* y, double* ydot) const {
    const PlanarPacking& p = *planar_;
    const int n = p.n;
    // Q beyond the base motion: gravity in {r} axes (at the mass centres) and point loads (their
    // moment arm along axis 3), kept per RFE only where there are loads
    Eigen::Vector3d gr = Eigen::Vector3d::Zero();
    if (def_.gravity.squaredNorm() > 0.0) gr = evaluateBase(def_.base, t).A0.topLeftCorner<3, 3>().transpose() * def_.gravity;
    const double* loads = nullptr;
    if (!def_.loads.empty()) {
        std::vector<double>& work = scratchBuffer(ScratchSlot::PlanarForces, 3 * static_cast<size_t>(n));
        std::fill(work.begin(), work.begin() + 3 * n, 0.0);
        for (size_t k = 0; k < def_.loads.size(); ++k) {
            const int i = loadElement_[k];
            if (i == 0) continue;
            const PointLoad& load = def_.loads[k];
            const double arm = load.x3 - div_.elements[i].x3c;
            double* g = work.data() + 3 * (i - 1);
            g[0] += load.force[0], g[1] += load.force[2];
            g[2] += arm * load.force[0] + load.moment[1];  // (η × F)_2 = η3 F1
        }
        loads = work.data();
    }
    // B q̇ + C q + F, the in-plane rows of (21)–(22) for motion in the plane, by coefficients
    // taken once per call: translation row j (x1, x3) of RFE i is
    //   m (bv_j0 v1 + bv_j1 v3 + cq_j0 x1 + cq_j1 x3 + f_j + x3c f'_j)
    // and the rotation row (h3 V00 + h1 V22)(2 φ̇2) + (h3 W00 + h1 W22) φ2 + h3 W20 − h1 W02
    double bv[2][2] = {}, cq[2][2] = {}, f[2] = {}, fx[2] = {}, rv[2] = {}, rq[2] = {}, rf[2] = {};
    if (movingBase()) {
        const BasePose base = basePose(t);
        const Eigen::Matrix3d R = base.A0.topLeftCorner<3, 3>();
        const Eigen::Matrix3d V = base.A0dot.topLeftCorner<3, 3>().transpose() * R;
        const Eigen::Matrix3d W = base.A0ddot.topLeftCorner<3, 3>().transpose() * R;
        const Eigen::RowVector3d w0 = base.A0ddot.topRightCorner<3, 1>().transpose() * R;
        const Eigen::RowVector3d w1 = base.A0ddot.block<3, 1>(0, 2).transpose() * R;
        for (int j = 0; j < 2; ++j) {
            const int c = 2 * j;  // x1 or x3
            bv[j][0] = 2.0 * V(0, c), bv[j][1] = 2.0 * V(2, c);
            cq[j][0] = W(0, c), cq[j][1] = W(2, c);
            f[j] = w0[c], fx[j] = w1[c];
        }
        rv[0] = 2.0 * V(0, 0), rv[1] = 2.0 * V(2, 2);  // times h3, h1
        rq[0] = W(0, 0), rq[1] = W(2, 2);
        rf[0] = W(2, 0), rf[1] = -W(0, 2);
    }
    const double alpha = def_.rayleigh.alpha;
    const bool omega = hasOmega(), damped = hasDamping_;
    // the constant parts of the translation rows, per unit mass
    const double f0 = gr[0] - f[0], f1 = gr[2] - f[1];
    // Two RFEs at a time, as packets (lane 0: RFE 2b, lane 1: RFE 2b + 1; the same operations in
    // the same order as one by one), in two passes. RFE i's [x1, x3, φ2] sit at
    // y + 12⌊i/2⌋ + 3(i mod 2), its rates 6 further. First the SDEs: SDE i (between RFE i − 1, or
    // the clamp, and RFE i; inPlaneSdeForce): Δx1 = x1P + φP zP − x1L − φL zL, Δx3 = x3P − x3L,
    // s = (c1 Δx1, c3 Δx3), and the moment k2 Δφ; it pushes RFE i by
    // −(s1, s3, k2 Δφ + zP s1 − Ω φP zP s3) and RFE i − 1 by (s1, s3, k2 Δφ + zL s1 − Ω φL zL s3).
    const int blocks = p.blocks;
    const auto& field = p.packed;
    auto packet = [](const std::vector<double>& values, int b) { return loadPair(values.data() + 2 * b); };
    std::vector<double>& work = scratchBuffer(ScratchSlot::PlanarSdeForces, 4 * (2 * static_cast<size_t>(blocks) + 1));
    double* sdeS1 = work.data();
    double* sdeS3 = sdeS1 + 2 * blocks + 1;
    double* sdeOnP = sdeS3 + 2 * blocks + 1;
    double* sdeOnL = sdeOnP + 2 * blocks + 1;
    const Pair omegaFactor = Pair::Constant(omega ? 1.0 : 0.0);
    static const double clamp[12] = {};
    for (int b = 0; b < blocks; ++b) {
        const double* rfeP = y + 12 * b;                          // RFEs 2b, 2b + 1
        const double* rfeL = b > 0 ? y + 12 * b - 9 : clamp;       // RFE 2b − 1 (its lane 1 is RFE 2b)
        const Pair x1P = gatherPair(rfeP, rfeP + 3), x3P = gatherPair(rfeP + 1, rfeP + 4), phiP = gatherPair(rfeP + 2, rfeP + 5);
        const Pair x1L = gatherPair(rfeL, rfeP), x3L = gatherPair(rfeL + 1, rfeP + 1), phiL = gatherPair(rfeL + 2, rfeP + 2);
        const Pair zl = packet(field[PlanarPacking::Zl], b), zp = packet(field[PlanarPacking::Zp], b);
        const Pair dx1 = (x1P + phiP * zp) - (x1L + phiL * zl), dx3 = x3P - x3L;
        Pair s1 = packet(field[PlanarPacking::C1], b) * dx1, s3 = packet(field[PlanarPacking::C3], b) * dx3;
        const Pair sf = packet(field[PlanarPacking::K2], b) * (phiP - phiL);
        Pair onP = sf + zp * s1 - omegaFactor * phiP * zp * s3, onL = sf + zl * s1 - omegaFactor * phiL * zl * s3;
        if (damped) {
            const double* vP = rfeP + 6;
            const Pair v1P = gatherPair(vP, vP + 3), v3P = gatherPair(vP + 1, vP + 4), wP = gatherPair(vP + 2, vP + 5);
            const Pair v1L = gatherPair(rfeL + 6, vP), v3L = gatherPair(rfeL + 7, vP + 1), wL = gatherPair(rfeL + 8, vP + 2);
            const Pair d1 = packet(field[PlanarPacking::Dc1], b) * ((v1P + wP * zp) - (v1L + wL * zl));
            const Pair d3 = packet(field[PlanarPacking::Dc3], b) * (v3P - v3L);
            const Pair df = packet(field[PlanarPacking::Dk2], b) * (wP - wL);
            s1 += d1, s3 += d3;
            onP += df + zp * d1, onL += df + zl * d1;
        }
        storePair(sdeS1 + 2 * b, s1), storePair(sdeS3 + 2 * b, s3);
        storePair(sdeOnP + 2 * b, onP), storePair(sdeOnL + 2 * b, onL);
    }
    // no SDE beyond the last RFE (nor between it and an odd n's phantom): −0 adds nothing
    for (double* forces : {sdeS1, sdeS3, sdeOnL}) forces[n] = -0.0;
    // Then the RFEs: the forces of their own (base motion, gravity, loads) and of SDE i and
    // i + 1, and the rates: q̇ = v, q̈ = force / mass (Rayleigh's α M q̇ taken off)
    const Pair bv00 = Pair::Constant(bv[0][0]), bv01 = Pair::Constant(bv[0][1]), bv10 = Pair::Constant(bv[1][0]);
    const Pair bv11 = Pair::Constant(bv[1][1]), cq00 = Pair::Constant(cq[0][0]), cq01 = Pair::Constant(cq[0][1]);
    const Pair cq10 = Pair::Constant(cq[1][0]), cq11 = Pair::Constant(cq[1][1]), fx0 = Pair::Constant(fx[0]);
    const Pair fx1 = Pair::Constant(fx[1]), f0s = Pair::Constant(f0), f1s = Pair::Constant(f1);
    const Pair rv0 = Pair::Constant(rv[0]), rv1 = Pair::Constant(rv[1]), rq0 = Pair::Constant(rq[0]);
    const Pair rq1 = Pair::Constant(rq[1]), rf0 = Pair::Constant(rf[0]), rf1 = Pair::Constant(rf[1]);
    const Pair alphas = Pair::Constant(alpha);
    auto next = [](const double* forces, int b) { return loadPair(forces + 2 * b + 1); };
    for (int b = 0; b < blocks; ++b) {
        const double* q = y + 12 * b;
        const double* v = q + 6;
        const Pair q0 = gatherPair(q, q + 3), q1 = gatherPair(q + 1, q + 4), q2 = gatherPair(q + 2, q + 5);
        const Pair v0 = gatherPair(v, v + 3), v1 = gatherPair(v + 1, v + 4), v2 = gatherPair(v + 2, v + 5);
        const Pair m = packet(field[PlanarPacking::M], b), x3c = packet(field[PlanarPacking::X3c], b);
        const Pair h1 = packet(field[PlanarPacking::H1], b), h3 = packet(field[PlanarPacking::H3], b);
        Pair force[3] = {
            m * (f0s - (bv00 * v0 + bv01 * v1 + cq00 * q0 + cq01 * q1 + x3c * fx0)) - loadPair(sdeS1 + 2 * b),
            m * (f1s - (bv10 * v0 + bv11 * v1 + cq10 * q0 + cq11 * q1 + x3c * fx1)) - loadPair(sdeS3 + 2 * b),
            -((h3 * rv0 + h1 * rv1) * v2 + (h3 * rq0 + h1 * rq1) * q2 + h3 * rf0 + h1 * rf1) - loadPair(sdeOnP + 2 * b)};
        if (loads)
            for (int j = 0; j < 3; ++j) force[j] += Pair(loads[6 * b + j], 2 * b + 1 < n ? loads[6 * b + 3 + j] : 0.0);
        force[0] += next(sdeS1, b), force[1] += next(sdeS3, b), force[2] += next(sdeOnL, b);
        const Pair mass[3] = {m, m, packet(field[PlanarPacking::Rotary], b)};
        const Pair rates[3] = {v0, v1, v2};
        double* out = ydot + 12 * b;
        for (int j = 0; j < 6; ++j) out[j] = v[j];
        for (int j = 0; j < 3; ++j) {
            const Pair a = (alpha != 0.0 ? force[j] - alphas * mass[j] * rates[j] : force[j]) / mass[j];
            scatterPair(out + 6 + j, out + 9 + j, a);
        }
    }
    if (n % 2 == 1) {  // the phantom at rest
        double* out = ydot + 12 * (n / 2) + 3;
        for (int j = 0; j < 3; ++j) out[j] = 0.0, out[6 + j] = 0.0;
    }
}

void Model::planarStateJacobian(double t, const double* y, BlockJacobian& out) const {
    const PlanarPacking& p = *planar_;
    if (p.exact) return planarExactJacobian(p.normal, t, y, out);
    const size_t size = 12 * static_cast<size_t>(p.n);
    std::vector<double>& work = scratchBuffer(ScratchSlot::PlanarJacobianState, size);
    embedPlanar(y, work.data());
    thread_local BlockJacobian full;  // reused: its blocks are allocated once per thread and n
    p.full->stateJacobian(t, work.data(), full);
    using Block = Eigen::Matrix<double, 12, 12>;
    out.lower.assign(p.blocks, Block::Zero());
    out.diag.assign(p.blocks, Block::Zero());
    out.upper.assign(p.blocks, Block::Zero());
    out.rfesPerBlock = 2;
    // RFE r's rows, RFE c's columns (|r − c| ≤ 1): the in-plane rows and columns of the full
    // 12×12 block, into the pairs' block at [q_a, q_b, q̇_a, q̇_b] slots
    for (int r = 0; r < p.n; ++r)
        for (int c = std::max(0, r - 1); c <= std::min(p.n - 1, r + 1); ++c) {
            const Block& from = c == r ? full.diag[r] : c < r ? full.lower[r] : full.upper[r];
            const int pr = r / 2, pc = c / 2;
            Block& to = pc == pr ? out.diag[pr] : pc < pr ? out.lower[pr] : out.upper[pr];
            const int rowAt = 3 * (r % 2), colAt = 3 * (c % 2);
            for (int hr = 0; hr < 12; hr += 6)
                for (int i = 0; i < 3; ++i)
                    for (int hc = 0; hc < 12; hc += 6)
                        for (int j = 0; j < 3; ++j)
                            to(hr + rowAt + i, hc + colAt + j) = from(hr + p.kept[i], hc + p.kept[j]);
        }
    if (p.n % 2 == 1)  // the phantom RFE: q̇ = q̇ and q̈ = 0, at rest
        for (int i = 0; i < 3; ++i) out.diag[p.blocks - 1](3 + i, 9 + i) = 1.0;
}

}  // namespace rfem
