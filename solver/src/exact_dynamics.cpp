// The exact variant: each RFE a rigid body with a finite rotation, Newton–Euler equations in the
// moving base frame {r}, SDE forces from exact_sde.hpp. O(n) right-hand side (each element's
// rotation maps formed once per evaluation, their trigonometry shared); the Jacobian block
// tridiagonal (RFE i couples only to i ± 1): the SDE terms exact, the rotational kinetic terms
// of each RFE by difference quotients of that RFE alone (exactStateJacobian).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "exact_sde.hpp"
#include "exact_sde_jacobian.hpp"
#include "exact_spring_pair.hpp"
#include "packet_pair.hpp"
#include "rfem/model.hpp"
#include "rotation_vector.hpp"
#include "scratch_buffer.hpp"
#include "time_memo.hpp"
#include "unit_quaternion.hpp"

namespace rfem {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// The motion of {r} in its own axes: angular velocity Ω and acceleration Ω̇ ([Ω]× = R0ᵀṘ0),
// velocity and acceleration of its origin.
struct FrameMotion {
    Mat3 R0;
    Vec3 omega, omegaDot, velocity, acceleration;
};

FrameMotion frameMotion(const BasePose& b) {
    FrameMotion f;
    f.R0 = b.A0.topLeftCorner<3, 3>();
    const Mat3 Rd = b.A0dot.topLeftCorner<3, 3>(), Rdd = b.A0ddot.topLeftCorner<3, 3>();
    f.omega = vee(f.R0.transpose() * Rd);
    f.omegaDot = vee(Rd.transpose() * Rd + f.R0.transpose() * Rdd);
    f.velocity = f.R0.transpose() * b.A0dot.topRightCorner<3, 1>();
    f.acceleration = f.R0.transpose() * b.A0ddot.topRightCorner<3, 1>();
    return f;
}

// the frame's motion at the last few times (time_memo.hpp), from the base pose at them
TimeMemo<FrameMotion>& baseMotionMemo() {
    thread_local TimeMemo<FrameMotion> memo;
    return memo;
}

Vec3 principalInertia(const RigidElement& el) { return {el.h2 + el.h3, el.h1 + el.h3, el.h1 + el.h2}; }

// 1/m and 1/I of every RFE of one model, per thread, formed when the model changes: the
// right-hand side multiplies by them instead of dividing (a division costs what ~10 products do);
// and I itself (formed per RFE and evaluation, 26 instructions: 1 % of an exact run)
struct InverseMasses {
    std::vector<double> mass;
    std::vector<Vec3> inertia;
    std::vector<Vec3> principal;
};

const InverseMasses& inverseMasses(std::uint64_t model, const LinkDivision& div) {
    thread_local std::uint64_t of = 0;  // 0: none yet (models count from 1)
    thread_local InverseMasses inverses;
    if (of != model || inverses.mass.size() != div.elements.size()) {
        inverses.mass.resize(div.elements.size());
        inverses.inertia.resize(div.elements.size());
        inverses.principal.resize(div.elements.size());
        for (size_t i = 0; i < div.elements.size(); ++i) {
            inverses.mass[i] = 1.0 / div.elements[i].m;
            inverses.principal[i] = principalInertia(div.elements[i]);
            inverses.inertia[i] = inverses.principal[i].cwiseInverse();
        }
        of = model;
    }
    return inverses;
}

// Poses and velocities of RFEs 0..n from the state; per thread, to avoid allocating per call.
struct ChainState {
    std::vector<RotationVectorMaps> maps;  // of φ_i (RFEs 1..n at 1..n): computed once per evaluation
    std::vector<RotationVectorTurn> turns;  // the same without J, J⁻¹ (the right-hand side's)
    std::vector<ElementPose> pose;
    std::vector<ElementVelocity> velocity;
    std::vector<Wrench> load;
};

std::vector<Mat3>& torqueMaps(int n) {
    thread_local std::vector<Mat3> maps;
    maps.resize(n + 1);
    return maps;
}

ChainState& chainState(int n) {
    thread_local ChainState s;
    s.maps.resize(n + 1);
    s.turns.resize(n + 1);
    s.pose.resize(n + 1);
    s.velocity.resize(n + 1);
    s.load.resize(n + 1);
    return s;
}

// the right-hand side's: of each φ its turn and J's coefficients alone, into s.turns
// (the angular velocities w only `withRates`, for the dampers: the Euler equations form them
// with J̇ φ̇, which shares their cross products)
void readChainTurns(const LinkDivision& div, const double* y, bool withRates, ChainState& s) {
    s.pose[0] = {};
    s.velocity[0] = {};
    for (int i = 1; i <= div.n; ++i) {
        const double* q = y + 12 * (i - 1);
        RotationVectorTurn& turn = s.turns[i];
        const Vec3 phi(q[3], q[4], q[5]);
        rotationVectorTurn(phi, turn);
        s.pose[i].turn = turn.turn;
        s.pose[i].R = Mat3::Identity() + turn.turn;
        s.pose[i].u = Vec3(q[0], q[1], q[2]);
        s.velocity[i].v = Vec3(q[6], q[7], q[8]);
        if (withRates) s.velocity[i].w = turn.jacobianTimes(phi, Vec3(q[9], q[10], q[11]));
    }
}

void readChain(const LinkDivision& div, const double* y, bool withVelocities, ChainState& s) {
    s.pose[0] = {};
    s.velocity[0] = {};
    for (int i = 1; i <= div.n; ++i) {
        const double* q = y + 12 * (i - 1);
        s.maps[i] = rotationVectorMaps(Vec3(q[3], q[4], q[5]));
        s.pose[i].turn = s.maps[i].turn;
        s.pose[i].R = Mat3::Identity() + s.pose[i].turn;
        s.pose[i].u = Vec3(q[0], q[1], q[2]);
        if (withVelocities) {
            s.velocity[i].v = Vec3(q[6], q[7], q[8]);
            s.velocity[i].w = s.maps[i].J * Vec3(q[9], q[10], q[11]);
        }
    }
}

// Σ of the SDE wrenches on every RFE into s.load. Springs without dampers on the rotation-vector
// measure two at a time where they can (exact_spring_pair.hpp: the same values, fewer
// instructions); the sums in the same order either way
void sdeLoads(const LinkDivision& div, bool withDampers, SdeRotation measure, ChainState& s) {
    std::fill(s.load.begin(), s.load.end(), Wrench{});
    auto add = [&](int i, const ExactSdeWrenches& w) {  // SDE i: RFEs i − 1 and i
        s.load[i - 1].force += w.onL.force;
        s.load[i - 1].torque += w.onL.torque;
        s.load[i].force += w.onP.force;
        s.load[i].torque += w.onP.torque;
    };
    const bool pairs = !withDampers && measure == SdeRotation::RotationVector;
    for (int i = 1; i <= div.n;) {
        ExactSdeWrenches a, b;
        if (pairs && i + 1 <= div.n &&
            exactSpringWrenchPair(div.springs[i - 1], s.pose[i - 1], s.pose[i], div.springs[i], s.pose[i], s.pose[i + 1], a, b)) {
            add(i, a);
            add(i + 1, b);
            i += 2;
            continue;
        }
        add(i, exactSdeWrenches(div.springs[i - 1], s.pose[i - 1], s.pose[i], s.velocity[i - 1], s.velocity[i], withDampers,
                                measure));
        ++i;
    }
}

// φ̈ of RFE i from its torque (SDEs and point loads, body axes): Euler's equations in the
// absolute angular velocity a = RᵀΩ + w (body axes), ȧ = RᵀΩ̇ − w × RᵀΩ + ẇ
// J⁻¹ x from full maps (the Jacobian's) or from a turn's coefficients (the right-hand side's);
// jacobianRate = J̇ φ̇
Vec3 jacobianInverseTimes(const RotationVectorMaps& maps, const Vec3& x) { return maps.Jinv * x; }
Vec3 jacobianInverseTimes(const RotationVectorTurn& turn, const Vec3& x) { return turn.jacobianInverseTimes(x); }

template <class Maps>
Vec3 rotationalAcceleration(const Vec3& inertia, const Vec3& inverseInertia, const Maps& maps, const Mat3& R,
                            const Vec3& w, const Vec3& jacobianRate, Vec3 torque, double alpha, const FrameMotion& base) {
    if (alpha != 0.0) torque -= alpha * inertia.cwiseProduct(w);
    const Vec3 omegaBody = R.transpose() * base.omega;
    const Vec3 a = omegaBody + w;
    const Vec3 adot = (torque - a.cross(inertia.cwiseProduct(a))).cwiseProduct(inverseInertia);
    const Vec3 wdot = adot - R.transpose() * base.omegaDot + w.cross(omegaBody);
    return jacobianInverseTimes(maps, wdot - jacobianRate);
}

// The torque of RFE i's point loads (body axes) at rotation R
Vec3 pointLoadTorque(const ModelDefinition& def, const std::vector<int>& loadElement, const LinkDivision& div, int i,
                     const Mat3& R) {
    Vec3 torque = Vec3::Zero();
    for (size_t k = 0; k < def.loads.size(); ++k) {
        if (loadElement[k] != i) continue;
        const PointLoad& load = def.loads[k];
        const Vec3 eta(0.0, 0.0, load.x3 - div.elements[i].x3c);
        torque += R.transpose() * load.moment + eta.cross(R.transpose() * load.force);
    }
    return torque;
}

}  // namespace
void Model::exactStateDerivative(double t, const double* y, double* ydot) const {
    const int n = div_.n;
    ChainState& s = chainState(n);
    readChainTurns(div_, y, hasDamping_, s);
    sdeLoads(div_, hasDamping_, def_.sdeRotation, s);
    const FrameMotion base = baseMotionMemo().at(instance_, t, [this](double at) { return frameMotion(basePose(at)); });
    const Vec3 gravity = base.R0.transpose() * def_.gravity;  // g in {r} axes
    const InverseMasses& inverses = inverseMasses(instance_, div_);
    // Ω̇×x + Ω×(Ω×x) = K x, K = [Ω̇]× + [Ω]×² = [Ω̇]× + ΩΩᵀ − |Ω|² I: once per evaluation, not per RFE
    Mat3 frameTerms = crossMatrix(base.omegaDot) + base.omega * base.omega.transpose();
    frameTerms.diagonal().array() -= base.omega.squaredNorm();
    for (size_t k = 0; k < def_.loads.size(); ++k) {
        const int i = loadElement_[k];
        if (i == 0) continue;  // carried by the clamp
        const PointLoad& load = def_.loads[k];
        const Vec3 eta(0.0, 0.0, load.x3 - div_.elements[i].x3c);
        const Mat3& R = s.pose[i].R;
        s.load[i].force += load.force;
        s.load[i].torque += R.transpose() * load.moment + eta.cross(R.transpose() * load.force);
    }
    for (int i = 1; i <= n; ++i) {
        const RigidElement& el = div_.elements[i];
        const ElementPose& pose = s.pose[i];
        const ElementVelocity& vel = s.velocity[i];
        const Vec3 x = pose.u + Vec3(0.0, 0.0, el.x3c);
        Vec3 force = s.load[i].force + el.m * gravity;
        if (def_.rayleigh.alpha != 0.0) force -= def_.rayleigh.alpha * el.m * vel.v;
        // translation in {r}: m(a_O + Ω̇×x + Ω×(Ω×x) + 2Ω×ẋ + ẍ) = f. Component by component in
        // scalars: as one vector expression its cross product reached the packets through the
        // stack, a stalled load per RFE
        const Vec3 frame = frameTerms * x;
        const Vec3& w = base.omega;
        const Vec3& v = vel.v;
        const double coriolis[3] = {w[1] * v[2] - w[2] * v[1], w[2] * v[0] - w[0] * v[2], w[0] * v[1] - w[1] * v[0]};
        Vec3 xdd;
        for (int j = 0; j < 3; ++j)
            xdd[j] = force[j] * inverses.mass[i] - base.acceleration[j] - frame[j] - 2.0 * coriolis[j];
        const double* q = y + 12 * (i - 1);
        const Vec3 phi(q[3], q[4], q[5]), phidot(q[9], q[10], q[11]);
        Vec3 bodyRate, jacobianRate;  // w = J φ̇ and J̇ φ̇
        s.turns[i].rates(phi, phidot, bodyRate, jacobianRate);
        const Vec3 phidd = rotationalAcceleration(inverses.principal[i], inverses.inertia[i], s.turns[i], pose.R, bodyRate,
                                                  jacobianRate, s.load[i].torque, def_.rayleigh.alpha, base);
        double* out = ydot + 12 * (i - 1);
        for (int j = 0; j < 6; ++j) out[j] = q[6 + j];
        for (int j = 0; j < 3; ++j) {
            out[6 + j] = xdd[j];
            out[9 + j] = phidd[j];
        }
    }
}

void Model::exactStateJacobian(double t, const double* y, BlockJacobian& out) const {
    // The SDE wrenches' derivatives exactly (exact_sde_jacobian.hpp), mapped to q̈ by 1/m and
    // J(φ)⁻¹ diag(1/I); the translational kinetic terms exactly (linear in u, u̇); the
    // rotational ones of each RFE, ∂φ̈_i/∂(φ_i, φ̇_i) at its wrench held fixed, by central
    // difference quotients of that RFE's Euler equations alone (12 evaluations per RFE, no
    // right-hand side)
    const int n = div_.n;
    ChainState& s = chainState(n);
    readChain(div_, y, true, s);
    sdeLoads(div_, hasDamping_, def_.sdeRotation, s);
    const FrameMotion base = baseMotionMemo().at(instance_, t, [this](double at) { return frameMotion(basePose(at)); });
    const double alpha = def_.rayleigh.alpha;
    const InverseMasses& inverses = inverseMasses(instance_, div_);
    // the blocks are zero (Model::stateJacobian assigns them): the kinematic rows' identity alone
    for (int m = 0; m < n; ++m) out.diag[m].block<6, 6>(0, 6).setIdentity();
    auto block = [&](int row, int col) -> Eigen::Matrix<double, 12, 12>& {  // RFEs 1..n
        return col == row ? out.diag[row - 1] : (col < row ? out.lower[row - 1] : out.upper[row - 1]);
    };
    auto end = [&](int i) {
        ExactSdeEnd e;
        e.pose = &s.pose[i];
        e.velocity = s.velocity[i];
        if (i > 0) {
            const double* q = y + 12 * (i - 1);
            e.maps = &s.maps[i];
            e.phi = Vec3(q[3], q[4], q[5]);
            e.phidot = Vec3(q[9], q[10], q[11]);
        }
        return e;
    };
    std::vector<Mat3>& torqueToPhidd = torqueMaps(n);
    for (int i = 1; i <= n; ++i)
        torqueToPhidd[i] = s.maps[i].Jinv * inverses.inertia[i].asDiagonal();
    for (int k = 1; k <= n; ++k) {
        const int l = k - 1, p = k;
        const Eigen::Matrix<double, 12, 24> G =
            exactSdeWrenchJacobian(div_.springs[k - 1], end(l), end(p), hasDamping_, def_.sdeRotation);
        for (int r = 0; r < 2; ++r) {
            const int rfe = r == 0 ? l : p;
            if (rfe == 0) continue;
            const double invMass = inverses.mass[rfe];
            for (int c = 0; c < 2; ++c) {
                const int col = c == 0 ? l : p;
                if (col == 0) continue;
                Eigen::Matrix<double, 12, 12>& B = block(rfe, col);
                B.block<3, 12>(6, 0) += invMass * G.block<3, 12>(6 * r, 12 * c);
                B.block<3, 12>(9, 0) += torqueToPhidd[rfe] * G.block<3, 12>(6 * r + 3, 12 * c);
            }
        }
    }
    const double step = std::cbrt(std::numeric_limits<double>::epsilon());
    for (int i = 1; i <= n; ++i) {
        Eigen::Matrix<double, 12, 12>& D = out.diag[i - 1];
        // ẍ = f/m − a_O − Ω̇×x − Ω×(Ω×x) − 2Ω×ẋ, f ∋ −α m ẋ
        const Mat3 W = crossMatrix(base.omega);
        D.block<3, 3>(6, 0) -= crossMatrix(base.omegaDot) + W * W;
        D.block<3, 3>(6, 6) -= 2.0 * W + alpha * Mat3::Identity();
        const double* q = y + 12 * (i - 1);
        const Vec3 phi(q[3], q[4], q[5]), phidot(q[9], q[10], q[11]);
        const Vec3 sdeTorque = s.load[i].torque;
        auto phidd = [&](const Vec3& f, const Vec3& fd, const RotationVectorMaps& maps) {
            const Mat3 R = Mat3::Identity() + maps.turn;
            const Vec3 torque = sdeTorque + pointLoadTorque(def_, loadElement_, div_, i, R);
            return rotationalAcceleration(inverses.principal[i], inverses.inertia[i], maps, R, maps.J * fd,
                                          rightJacobianRate(maps, f, fd), torque, alpha, base);
        };
        for (int c = 0; c < 6; ++c) {
            const bool rate = c >= 3;
            const int j = c % 3;
            const double h = step * std::max(1.0, std::abs(rate ? phidot[j] : phi[j]));
            Vec3 fp = phi, fm = phi, dp = phidot, dm = phidot;
            (rate ? dp : fp)[j] += h;
            (rate ? dm : fm)[j] -= h;
            const Vec3 plus = rate ? phidd(fp, dp, s.maps[i]) : phidd(fp, dp, rotationVectorMaps(fp));
            const Vec3 minus = rate ? phidd(fm, dm, s.maps[i]) : phidd(fm, dm, rotationVectorMaps(fm));
            D.block<3, 1>(9, rate ? 9 + j : 3 + j) += (plus - minus) / (2.0 * h);
        }
    }
}

void Model::exactElasticForces(const double* q, double* out) const {
    // ∂V/∂q: the spring wrench with the torque mapped to φ by δ = J(φ) δφ
    const int n = div_.n;
    ChainState& s = chainState(n);
    std::vector<double>& y = scratchBuffer(ScratchSlot::ExactElasticState, static_cast<size_t>(stateSize()));
    std::fill(y.begin(), y.begin() + stateSize(), 0.0);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 6; ++j) y[12 * i + j] = q[6 * i + j];
    readChain(div_, y.data(), false, s);
    sdeLoads(div_, false, def_.sdeRotation, s);
    for (int i = 1; i <= n; ++i) {
        const Vec3 torque = s.maps[i].J.transpose() * s.load[i].torque;
        for (int j = 0; j < 3; ++j) {
            out[6 * (i - 1) + j] = -s.load[i].force[j];
            out[6 * (i - 1) + 3 + j] = -torque[j];
        }
    }
}

bool Model::reparametrize(double* y) const {
    if (def_.variant != Variant::Exact) return false;
    bool changed = false;
    for (int i = 0; i < div_.n; ++i) {
        double* q = y + 12 * i;
        const Vec3 phi(q[3], q[4], q[5]);
        // checked at every output: the square root only near the threshold (the same test)
        constexpr double kWellInside2 = (1.25 * M_PI) * (1.25 * M_PI) * (1.0 - 1e-9);
        if (phi.squaredNorm() <= kWellInside2) continue;
        const double angle = phi.norm();
        if (angle <= 1.25 * M_PI) continue;
        const Vec3 shadow = phi * (1.0 - 2.0 * M_PI / angle);
        const Vec3 phidot = rightJacobianInverse(shadow) * (rightJacobian(phi) * Vec3(q[9], q[10], q[11]));
        for (int j = 0; j < 3; ++j) {
            q[3 + j] = shadow[j];
            q[9 + j] = phidot[j];
        }
        changed = true;
    }
    return changed;
}

TipDisplacement Model::exactTipDisplacement(const double* q) const {
    const int n = div_.n;
    const double* qn = q + 6 * (n - 1);
    const Vec3 phi(qn[3], qn[4], qn[5]);
    // one turn for both the tip's place and its angle (R = I + turn), and of the X-Y-Z angles
    // the third alone, θ3 = atan2(−R01, R00) as eulerXyzAngles has it
    const Mat3 turn = turnOfVector(phi);
    const Vec3 eta(0.0, 0.0, div_.length - div_.elements[n].x3c);
    const Vec3 u = Vec3(qn[0], qn[1], qn[2]) + turn * eta;
    TipDisplacement tip;
    tip.U2 = -u[0];
    tip.U3 = -u[1];
    tip.theta = std::atan2(-(0.0 + turn(0, 1)), 1.0 + turn(0, 0));  // 0.0 + as in I + turn: a −0 stays +0
    tip.U = u[2];
    return tip;
}

namespace {

// What the kinetic energy needs of one RFE (or two in lanes): m, x3c and the principal inertia
template <class T>
struct ElementMassOf {
    T m, x3c;
    Vec3Of<T> inertia;
};
ElementMassOf<double> elementMass(const RigidElement& el) { return {el.m, el.x3c, principalInertia(el)}; }
ElementMassOf<Eigen::Array2d> elementMass(const RigidElement& a, const RigidElement& b) {
    Lanes3 inertia;
    inertia.row(0) = principalInertia(a).transpose();
    inertia.row(1) = principalInertia(b).transpose();
    return {{a.m, b.m}, {a.x3c, b.x3c}, inertia};
}

// The base's motion in {r} axes, in every lane: Ω, the origin's velocity and e3 (x = u + x3c e3)
template <class T>
struct SampleFrameOf {
    Vec3Of<T> omega, velocity, axis3;
};
Vec3 lanesOf(const Vec3& v, double) { return v; }
Lanes3 lanesOf(const Vec3& v, const Eigen::Array2d&) { return v.transpose().replicate<2, 1>(); }
template <class T>
inline SampleFrameOf<T> sampleFrame(const Vec3& omega, const Vec3& velocity) {
    return {lanesOf(omega, T()), lanesOf(velocity, T()), lanesOf(Vec3::UnitZ(), T())};
}

// RFE i's kinetic energy ½ m |v_abs|² + ½ aᵀ I a (a = RᵀΩ + w) and SDE i's strain energy, RFE
// i − 1 at rotation `last` and place `lastU`: of one RFE or of two side by side (lanes)
template <class T>
inline void rfeEnergies(const SampleFrameOf<T>& frame, const ElementMassOf<T>& el, const SdeConstantsOf<T>& sde,
                        SdeRotation measure, const QuaternionAndRateOf<T>& now, const Vec3Of<T>& u, const Vec3Of<T>& v,
                        const UnitQuaternionOf<T>& last, const Vec3Of<T>& lastU, T& kinetic, T& elastic) {
    const Vec3Of<T> x = u + scaled(el.x3c, frame.axis3);
    const Vec3Of<T> vAbs = frame.velocity + cross(frame.omega, x) + v;  // in {0}, {r} axes
    const Vec3Of<T> a = rotateBack(now.q, frame.omega) + now.omega;
    T spin = filled<T>(0.0);
    for (int j = 0; j < 3; ++j) spin += component(el.inertia, j) * component(a, j) * component(a, j);
    kinetic += 0.5 * el.m * dot(vAbs, vAbs) + 0.5 * spin;
    elastic += exactSdeEnergy(sde, exactSdeDeformation(sde, last, lastU, now.q, u, measure));
}

// RFEs i, i + 1's masses and SDEs i, i + 1's constants in lanes, for i = 1, 3, 5, …: per model
// and thread, formed when the model changes (packing them per sample cost a tenth of it)
struct PairConstants {
    ElementMassOf<Eigen::Array2d> mass;
    SdeConstantsOf<Eigen::Array2d> sde;
};

const std::vector<PairConstants>& pairConstants(std::uint64_t model, const LinkDivision& div) {
    thread_local std::uint64_t of = 0;  // 0: none yet (models count from 1)
    thread_local std::vector<PairConstants> pairs;
    if (of != model || pairs.size() != static_cast<size_t>(div.n / 2)) {
        pairs.clear();
        for (int i = 1; i + 1 <= div.n; i += 2)
            pairs.push_back({elementMass(div.elements[i], div.elements[i + 1]), sdeConstants(div.springs[i - 1], div.springs[i])});
        of = model;
    }
    return pairs;
}

// two RFEs' entries j, j + 1, j + 2 of state (12 per RFE) q in lanes, each column loaded
// straight into its packet (packet_pair.hpp: built from scalars through the stack, its loads stalled)
Lanes3 lanesAt(const double* q, int j) {
    Lanes3 out;
    for (int k = 0; k < 3; ++k) storePair(out.col(k).data(), gatherPair(q + j + k, q + 12 + j + k));
    return out;
}

}  // namespace

Energies Model::exactEnergies(double t, const double* y) const {
    // per RFE its rotation as a unit quaternion and its angular velocity only (unit_quaternion.hpp:
    // one sincos of |φ|/2, no 3 × 3 matrix; an output sample needs no J⁻¹, J̇); each SDE between
    // the last RFE and this one; of the base's motion Ω and the origin's velocity alone
    // (frameMotion's expressions). The RFEs two at a time in SSE lanes, an odd count's last alone.
    const BasePose b = basePose(t);
    const Mat3 R0 = b.A0.topLeftCorner<3, 3>(), Rd = b.A0dot.topLeftCorner<3, 3>();
    const Vec3 omega = vee(R0.transpose() * Rd);
    const Vec3 velocity = R0.transpose() * b.A0dot.topRightCorner<3, 1>();
    const SdeRotation measure = def_.sdeRotation;
    Energies e;
    {  // RFE 0, the clamp: at rest in {r}
        const RigidElement& el = div_.elements[0];
        const Vec3 vAbs = velocity + omega.cross(Vec3(0.0, 0.0, el.x3c));
        e.kinetic += 0.5 * el.m * vAbs.squaredNorm() + 0.5 * omega.dot(principalInertia(el).cwiseProduct(omega));
    }
    const SampleFrameOf<Eigen::Array2d> lanes = sampleFrame<Eigen::Array2d>(omega, velocity);
    Eigen::Array2d kinetic = Eigen::Array2d::Zero(), elastic = Eigen::Array2d::Zero();
    UnitQuaternion last;  // the last RFE's rotation and place
    Vec3 lastU = Vec3::Zero();
    const std::vector<PairConstants>& pairs = pairConstants(instance_, div_);
    int i = 1;
    for (; i + 1 <= div_.n; i += 2) {  // RFEs i, i + 1 in lanes 0, 1
        const double* q = y + 12 * (i - 1);
        const QuaternionAndRateOf<Eigen::Array2d> now = quaternionAndRate(lanesAt(q, 3), lanesAt(q, 9));
        const Lanes3 u = lanesAt(q, 0);
        // lane 1's last RFE is lane 0's
        UnitQuaternionLanes lasts;
        Lanes3 lastUs;
        lasts.w = joinLow(last.w, now.q.w);
        for (int k = 0; k < 3; ++k) {
            storePair(lasts.v.col(k).data(), joinLow(last.v[k], now.q.v.col(k)));
            storePair(lastUs.col(k).data(), joinLow(lastU[k], u.col(k)));
        }
        const PairConstants& pair = pairs[i / 2];
        rfeEnergies(lanes, pair.mass, pair.sde, measure, now, u, lanesAt(q, 6), lasts, lastUs, kinetic, elastic);
        last = lane(now.q, 1);
        lastU = u.row(1).transpose();
    }
    e.kinetic += kinetic.sum();
    e.elastic += elastic.sum();
    if (i == div_.n) {  // an odd count's last RFE
        const double* q = y + 12 * (i - 1);
        const QuaternionAndRate now = quaternionAndRate(Vec3(q[3], q[4], q[5]), Vec3(q[9], q[10], q[11]));
        rfeEnergies(sampleFrame<double>(omega, velocity), elementMass(div_.elements[i]), sdeConstants(div_.springs[i - 1]),
                    measure, now, Vec3(q[0], q[1], q[2]), Vec3(q[6], q[7], q[8]), last, lastU, e.kinetic, e.elastic);
    }
    return e;
}

}  // namespace rfem
