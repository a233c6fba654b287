// Assembly of the equations of motion (38): O(n) right-hand side and block Jacobian.
#include <atomic>
#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

#include "rfem/model.hpp"
#include "rotation_vector.hpp"
#include "scratch_buffer.hpp"
#include "time_memo.hpp"

namespace rfem {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// Pose of the undeformed frame {i'} of an RFE: A0 · translation(0, 0, x3c), and likewise for
// the derivatives (the translation is constant).
Eigen::Matrix4d shiftAlongAxis3(const Eigen::Matrix4d& A, double x3c) {
    Eigen::Matrix4d out = A;
    out.col(3) += A.col(2) * x3c;
    return out;
}

}  // namespace

Model::Model(const ModelDefinition& definition) : def_(definition), base_(definition.base) {
    static std::atomic<std::uint64_t> instances{0};
    instance_ = ++instances;
    if (def_.variant == Variant::Rigid) def_.n = 0;
    div_ = divideLink(def_.segments, def_.n);
    // Rayleigh βK joins the SDE dampers: both are linear in the rates with K's pattern
    for (SpringDampingElement& s : div_.springs)
        for (int j = 0; j < 3; ++j) {
            s.dc[j] += def_.rayleigh.beta * s.c[j];
            s.dk[j] += def_.rayleigh.beta * s.k[j];
        }
    hasDamping_ = def_.rayleigh.alpha != 0.0;
    for (const SpringDampingElement& sd : div_.springs)
        for (int j = 0; j < 3; ++j) hasDamping_ = hasDamping_ || sd.dc[j] != 0.0 || sd.dk[j] != 0.0;
    for (const PointLoad& load : def_.loads) {
        int owner = 0;
        for (int i = 0; i <= div_.n; ++i)
            if (load.x3 >= div_.elements[i].x3begin && load.x3 <= div_.elements[i].x3end) owner = i;
        loadElement_.push_back(owner);
    }
}

bool Model::hasOmega() const {
    return def_.variant == Variant::Nonlinear || def_.variant == Variant::StaticNonlinear;
}

bool Model::movingBase() const {
    return def_.variant == Variant::Linear || def_.variant == Variant::Nonlinear ||
           def_.variant == Variant::Rigid || def_.variant == Variant::Exact;
}

BasePose Model::basePose(double t) const {
    // at the last few times (time_memo.hpp): the DH chain with its derivatives cost a tenth of
    // the in-plane right-hand side (2.5 % of a planar run)
    thread_local TimeMemo<BasePose> memo;
    return memo.at(instance_, t, [this](double at) {
        BasePose pose = base_.evaluate(at);
        if (!movingBase()) {
            pose.A0dot.setZero();
            pose.A0ddot.setZero();
        }
        return pose;
    });
}

namespace {

// The entries of V = Ȧ_i0ᵀ A_i0 and W = Ä_i0ᵀ A_i0 that (21)–(22) use: their 3×3 blocks are
// ṘᵀR and R̈ᵀR for every RFE (the shift along axis 3 changes only column 4), and row 4 of W is
// (p̈0 + R̈ e3 x3c)ᵀ R = w0 + x3c w1. So the base pose is reduced once per time, not per RFE.
struct BaseRates {
    Eigen::Matrix3d V3, W3;
    Eigen::RowVector3d w0, w1;
};

BaseRates baseRates(const BasePose& base) {
    const Eigen::Matrix3d R = base.A0.topLeftCorner<3, 3>();
    BaseRates r;
    r.V3 = base.A0dot.topLeftCorner<3, 3>().transpose() * R;
    r.W3 = base.A0ddot.topLeftCorner<3, 3>().transpose() * R;
    r.w0 = base.A0ddot.topRightCorner<3, 1>().transpose() * R;
    r.w1 = base.A0ddot.block<3, 1>(0, 2).transpose() * R;
    return r;
}

KineticBlock blockOf(const RigidElement& el, const BaseRates& r) {
    Eigen::Matrix4d V = Eigen::Matrix4d::Zero(), W = Eigen::Matrix4d::Zero();
    V.topLeftCorner<3, 3>() = r.V3;
    W.topLeftCorner<3, 3>() = r.W3;
    W.block<1, 3>(3, 0) = r.w0 + el.x3c * r.w1;
    return kineticBlock(el, V, W);
}

// B v + C q + F of one RFE, the closed forms (21)–(22) applied without forming B and C: both are
// block diagonal, with m Xᵀ on the translations and the pattern of fill() in kinetic_terms.cpp
// on the rotations (X = V for B, twice, and W for C). The right-hand side's inner loop.
Vec6 kineticForce(const RigidElement& el, const BaseRates& r, const Vec6& q, const Vec6& v) {
    const double h1 = el.h1, h2 = el.h2, h3 = el.h3, m = el.m;
    auto rotations = [&](const Eigen::Matrix3d& X, const Eigen::Vector3d& u) {
        return Eigen::Vector3d((h3 * X(1, 1) + h2 * X(2, 2)) * u[0] - h3 * X(0, 1) * u[1] - h2 * X(0, 2) * u[2],
                               -h3 * X(1, 0) * u[0] + (h3 * X(0, 0) + h1 * X(2, 2)) * u[1] - h1 * X(1, 2) * u[2],
                               -h2 * X(2, 0) * u[0] - h1 * X(2, 1) * u[1] + (h2 * X(0, 0) + h1 * X(1, 1)) * u[2]);
    };
    const Eigen::Matrix3d& V = r.V3;
    const Eigen::Matrix3d& W = r.W3;
    Vec6 out;
    out.head<3>() = m * (2.0 * (V.transpose() * v.head<3>()) + W.transpose() * q.head<3>() +
                         (r.w0 + el.x3c * r.w1).transpose());
    out.tail<3>() = 2.0 * rotations(V, v.tail<3>()) + rotations(W, q.tail<3>()) +
                    Eigen::Vector3d(-h3 * W(2, 1) + h2 * W(1, 2), h3 * W(2, 0) - h1 * W(0, 2), -h2 * W(1, 0) + h1 * W(0, 1));
    return out;
}

}  // namespace

std::vector<KineticBlock> Model::kineticBlocks(const BasePose& base) const {
    const BaseRates rates = baseRates(base);
    std::vector<KineticBlock> blocks;
    blocks.reserve(div_.n);
    for (int i = 1; i <= div_.n; ++i) blocks.push_back(blockOf(div_.elements[i], rates));
    return blocks;
}

void Model::assembleSdeForces(const double* x, std::array<double, 3> SpringDampingElement::*c,
                              std::array<double, 3> SpringDampingElement::*k, bool withOmega, double* out) const {
    std::fill(out, out + dofs(), 0.0);
    for (int i = 1; i <= div_.n; ++i) {
        const SpringDampingElement& s = div_.springs[i - 1];
        const double* xL = i > 1 ? x + 6 * (i - 2) : nullptr;
        const SdeForce f = sdeForce(s, s.*c, s.*k, xL, x + 6 * (i - 1), withOmega);
        if (xL)
            for (int j = 0; j < 6; ++j) out[6 * (i - 2) + j] += f.onL[j];
        for (int j = 0; j < 6; ++j) out[6 * (i - 1) + j] += f.onP[j];
    }
}

void Model::elasticForces(const double* q, double* out) const {
    if (def_.variant == Variant::Exact) return exactElasticForces(q, out);
    assembleSdeForces(q, &SpringDampingElement::c, &SpringDampingElement::k, hasOmega(), out);
}

void Model::dampingForces(const double* qdot, double* out) const {
    // the SDE dampers (with Rayleigh's βK folded in) act like springs on the rates
    assembleSdeForces(qdot, &SpringDampingElement::dc, &SpringDampingElement::dk, false, out);
    if (def_.rayleigh.alpha != 0.0)
        for (int i = 1; i <= div_.n; ++i) {
            const RigidElement& el = div_.elements[i];
            const Vec6 Mi = massDiagonal(el);
            for (int j = 0; j < 6; ++j) out[6 * (i - 1) + j] += def_.rayleigh.alpha * Mi[j] * qdot[6 * (i - 1) + j];
        }
}

void Model::externalLoads(double t, double* out) const {
    std::fill(out, out + dofs(), 0.0);
    if (div_.n == 0) return;
    if (def_.gravity.squaredNorm() > 0.0) {
        const Eigen::Matrix3d R0 = evaluateBase(def_.base, t).A0.topLeftCorner<3, 3>();
        const Eigen::Vector3d gr = R0.transpose() * def_.gravity;  // g in {r} axes
        for (int i = 1; i <= div_.n; ++i)
            for (int j = 0; j < 3; ++j) out[6 * (i - 1) + j] += div_.elements[i].m * gr[j];
    }
    for (size_t k = 0; k < def_.loads.size(); ++k) {
        const int i = loadElement_[k];
        if (i == 0) continue;  // carried by the clamp
        const PointLoad& load = def_.loads[k];
        const Eigen::Vector3d eta(0.0, 0.0, load.x3 - div_.elements[i].x3c);
        const Eigen::Vector3d moment = eta.cross(load.force) + load.moment;  // δu = δx + δφ × η
        for (int j = 0; j < 3; ++j) {
            out[6 * (i - 1) + j] += load.force[j];
            out[6 * (i - 1) + 3 + j] += moment[j];
        }
    }
}

void Model::stateDerivative(double t, const double* y, double* ydot) const {
    if (planar_) return planarStateDerivative(t, y, ydot);
    const int n = div_.n, nd = dofs();
    if (n == 0) return;
    if (def_.variant == Variant::Exact) return exactStateDerivative(t, y, ydot);
    // per thread, so that a const Model can be shared by threads without allocating here
    std::vector<double>& work = scratchBuffer(ScratchSlot::RightHandSide, 4 * static_cast<size_t>(nd));
    double *q = work.data(), *v = q + nd, *g = v + nd, *tmp = g + nd;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 6; ++j) {
            q[6 * i + j] = y[12 * i + j];
            v[6 * i + j] = y[12 * i + 6 + j];
        }
    // g = Q − L q̇ − (K q + Ω)
    externalLoads(t, g);
    elasticForces(q, tmp);
    for (int k = 0; k < nd; ++k) g[k] -= tmp[k];
    if (hasDamping_) {
        dampingForces(v, tmp);
        for (int k = 0; k < nd; ++k) g[k] -= tmp[k];
    }

    const bool moving = movingBase();
    const BaseRates rates = moving ? baseRates(basePose(t)) : BaseRates{};
    for (int i = 0; i < n; ++i) {
        const RigidElement& el = div_.elements[i + 1];
        Eigen::Map<const Vec6> qi(q + 6 * i), vi(v + 6 * i);
        Eigen::Map<Vec6> gi(g + 6 * i);
        if (moving) gi -= kineticForce(el, rates, qi, vi);
        const Vec6 Mi = massDiagonal(el);
        for (int j = 0; j < 6; ++j) {
            ydot[12 * i + j] = v[6 * i + j];
            ydot[12 * i + 6 + j] = gi[j] / Mi[j];
        }
    }
}

void Model::stateJacobian(double t, const double* y, BlockJacobian& out) const {
    if (planar_) return planarStateJacobian(t, y, out);
    const int n = div_.n;
    using Block = Eigen::Matrix<double, 12, 12>;
    out.lower.assign(n, Block::Zero());
    out.diag.assign(n, Block::Zero());
    out.upper.assign(n, Block::Zero());
    out.rfesPerBlock = 1;
    if (n == 0) return;
    if (def_.variant == Variant::Exact) return exactStateJacobian(t, y, out);
    const bool omega = hasOmega(), moving = movingBase();
    // the base reduced once; each RFE's kinetic block formed where it is used (a vector of all of
    // them would be allocated, and its pages faulted in, at every call)
    const BaseRates rates = moving ? baseRates(basePose(t)) : BaseRates{};

    // −∂(elastic + damping force)/∂y, assembled SDE by SDE into the rows of q̈
    for (int i = 1; i <= n; ++i) {
        const SpringDampingElement& s = div_.springs[i - 1];
        const double* qL = i > 1 ? y + 12 * (i - 2) : nullptr;
        const double* qP = y + 12 * (i - 1);
        const Eigen::Matrix<double, 12, 12> Ts = sdeTangent(s, s.c, s.k, qL, qP, omega);
        const Eigen::Matrix<double, 12, 12> Td = sdeTangent(s, s.dc, s.dk, qL, qP, false);
        // blocks of the SDE tangent: rows (l, p) × columns (l, p), each 6×6 in q; in the state
        // the q columns are 0..5 and the q̇ columns 6..11 of each RFE
        auto add = [&](Block& target, int r, int c) {
            target.block<6, 6>(6, 0) -= Ts.block<6, 6>(6 * r, 6 * c);
            target.block<6, 6>(6, 6) -= Td.block<6, 6>(6 * r, 6 * c);
        };
        const int p = i - 1;  // 0-based RFE index of p
        add(out.diag[p], 1, 1);
        if (qL) {
            add(out.diag[p - 1], 0, 0);
            add(out.upper[p - 1], 0, 1);
            add(out.lower[p], 1, 0);
        }
    }
    for (int i = 0; i < n; ++i) {
        const RigidElement& el = div_.elements[i + 1];
        const Vec6 Mi = massDiagonal(el);
        Block& D = out.diag[i];
        D.block<6, 6>(0, 6).setIdentity();
        D.block<6, 6>(6, 6).diagonal() -= def_.rayleigh.alpha * Mi;
        if (moving) {
            const KineticBlock kb = blockOf(el, rates);
            D.block<6, 6>(6, 0) -= kb.C;
            D.block<6, 6>(6, 6) -= kb.B;
        }
        const Vec6 invM = Mi.cwiseInverse();
        D.bottomRows<6>() = invM.asDiagonal() * D.bottomRows<6>();
        out.lower[i].bottomRows<6>() = invM.asDiagonal() * out.lower[i].bottomRows<6>();
        out.upper[i].bottomRows<6>() = invM.asDiagonal() * out.upper[i].bottomRows<6>();
    }
}

TipDisplacement Model::tipDisplacement(const double* q) const {
    TipDisplacement tip;
    const int n = div_.n;
    if (n == 0) return tip;
    if (def_.variant == Variant::Exact) return exactTipDisplacement(q);
    const double* qn = q + 6 * (n - 1);
    const Eigen::Vector3d x(qn[0], qn[1], qn[2]), phi(qn[3], qn[4], qn[5]);
    const Eigen::Vector3d eta(0.0, 0.0, div_.length - div_.elements[n].x3c);
    const Eigen::Vector3d u = x + phi.cross(eta);
    tip.U2 = -u[0];
    tip.U3 = -u[1];
    tip.theta = phi[2];
    tip.U = u[2];
    return tip;
}

Energies Model::energies(double t, const double* y) const {
    if (def_.variant == Variant::Exact) return exactEnergies(t, y);
    Energies e;
    const BasePose base = basePose(t);
    // Ḃ = d/dt (A0 · shift(x3c) · A_i) = shift(Ȧ0) A_i + shift(A0) Ȧ_i. Its bottom row is zero, and
    // with A_i = I + [[φ]×, x; 0, 0] and Ȧ_i = [[φ̇]×, ẋ; 0, 0] its top rows are
    // shift(Ȧ0)_top + Ṙ0 [[φ]×, x] + R0 [[φ̇]×, ẋ] (called once per output sample)
    const Eigen::Matrix3d R0 = base.A0.topLeftCorner<3, 3>(), R0dot = base.A0dot.topLeftCorner<3, 3>();
    for (int i = 0; i <= div_.n; ++i) {
        const RigidElement& el = div_.elements[i];
        Eigen::Matrix<double, 3, 4> Bdot = base.A0dot.topRows<3>();
        Bdot.col(3) += Bdot.col(2) * el.x3c;
        if (i > 0) {
            const double* q = y + 12 * (i - 1);
            const double* v = q + 6;
            Eigen::Matrix<double, 3, 4> dA, dAdot;
            dA << 0, -q[5], q[4], q[0], q[5], 0, -q[3], q[1], -q[4], q[3], 0, q[2];
            dAdot << 0, -v[5], v[4], v[0], v[5], 0, -v[3], v[1], -v[4], v[3], 0, v[2];
            Bdot.noalias() += R0dot * dA;
            Bdot.noalias() += R0 * dAdot;
        }
        const Eigen::Vector4d H(el.h1, el.h2, el.h3, el.m);
        e.kinetic += 0.5 * Bdot.colwise().squaredNorm().dot(H.transpose());  // ½ tr(Ḃ H Ḃᵀ)
    }
    for (int i = 1; i <= div_.n; ++i) {
        const SpringDampingElement& s = div_.springs[i - 1];
        const double* qL = i > 1 ? y + 12 * (i - 2) : nullptr;
        const double* qP = y + 12 * (i - 1);
        const SdeDeformation d = sdeDeformation(s, qL, qP);  // V_e of (31) with (34)
        for (int j = 0; j < 3; ++j)
            e.elastic += 0.5 * (s.c[j] * d.dx[j] * d.dx[j] + s.k[j] * d.dphi[j] * d.dphi[j]);
    }
    return e;
}

Eigen::Matrix4d Model::elementPose(double t, int i, const double* q) const {
    const RigidElement& el = div_.elements[i];
    Eigen::Matrix4d local = Eigen::Matrix4d::Identity();
    if (i > 0) {
        const double* qi = q + 6 * (i - 1);
        // drawing only: the exact rotation of the rotation vector, so that magnified
        // deformations stay rigid boxes; it agrees with (5) to first order
        local.topLeftCorner<3, 3>() = rotationOfVector(Eigen::Vector3d(qi[3], qi[4], qi[5]));
        local.topRightCorner<3, 1>() = Eigen::Vector3d(qi[0], qi[1], qi[2]);
    }
    return shiftAlongAxis3(evaluateBase(def_.base, t).A0, el.x3c) * local;
}

}  // namespace rfem
