// Two SDEs in lanes: exact_sde.cpp's kinematics() and exactSdeWrenches() on the rotation-vector
// measure, written out entry by entry in the association Eigen gives each expression there
// (measured, and held by ExactSpringPair.SameBitsAsOneAtATime):
//   M v of a 3 × 3 M: rows 0 and 1 ((a0 + a1) + a2), row 2 a0 + (a1 + a2); Mᵀ v, Aᵀ B entries,
//   dot products and squared norms ((a0 + a1) + a2); the trace T00 + (T11 + T22).
#include "exact_spring_pair.hpp"

#include "packet_pair.hpp"

namespace rfem {
namespace {

using Lane = Eigen::Array2d;

Lane lanes(double x, double y) {
    Lane p;
    p << x, y;
    return p;
}

struct Mat3Lanes {
    Lane m[3][3];
};

Mat3Lanes lanes(const Eigen::Matrix3d& x, const Eigen::Matrix3d& y) {
    Mat3Lanes out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) out.m[i][j] = lanes(x(i, j), y(i, j));
    return out;
}

// M v: rows 0 and 1 ((a0 + a1) + a2), row 2 a0 + (a1 + a2)
[[gnu::always_inline]] inline void times(const Mat3Lanes& M, const Lane (&v)[3], Lane (&out)[3]) {
    out[0] = (M.m[0][0] * v[0] + M.m[0][1] * v[1]) + M.m[0][2] * v[2];
    out[1] = (M.m[1][0] * v[0] + M.m[1][1] * v[1]) + M.m[1][2] * v[2];
    out[2] = M.m[2][0] * v[0] + (M.m[2][1] * v[1] + M.m[2][2] * v[2]);
}
// entry i of Mᵀ v
Lane transposeTimes(const Mat3Lanes& M, int i, const Lane (&v)[3]) {
    return (M.m[0][i] * v[0] + M.m[1][i] * v[1]) + M.m[2][i] * v[2];
}
// entry i of a × b
Lane crossEntry(const Lane (&a)[3], const Lane (&b)[3], int i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    return a[j] * b[k] - a[k] * b[j];
}

}  // namespace

bool exactSpringWrenchPair(const SpringDampingElement& a, const ElementPose& la, const ElementPose& pa,
                           const SpringDampingElement& b, const ElementPose& lb, const ElementPose& pb,
                           ExactSdeWrenches& wa, ExactSdeWrenches& wb) {
    if (la.turn.isZero(0.0) || lb.turn.isZero(0.0)) return false;  // the one-SDE code's clamp branch
    const Mat3Lanes lt = lanes(la.turn, lb.turn), lR = lanes(la.R, lb.R), pR = lanes(pa.R, pb.R),
                    pt = lanes(pa.turn, pb.turn);
    // Q − I = l.turnᵀ p.R + p.turn
    Mat3Lanes T;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i)
            T.m[i][j] = lt.m[0][i] * pR.m[0][j] + lt.m[1][i] * pR.m[1][j] + lt.m[2][i] * pR.m[2][j] + pt.m[i][j];
    // θ = vectorOfTurn(Q − I): by its series in lanes (skew part s, sin² = |s|², cos = 1 + tr/2)
    // where both relative rotations are small, else lane by lane by vectorOfTurn itself
    const Lane s[3] = {0.5 * (T.m[2][1] - T.m[1][2]), 0.5 * (T.m[0][2] - T.m[2][0]), 0.5 * (T.m[1][0] - T.m[0][1])};
    const Lane sine2 = (s[0] * s[0] + s[1] * s[1]) + s[2] * s[2];
    const Lane cosine = 1.0 + 0.5 * (T.m[0][0] + (T.m[1][1] + T.m[2][2]));
    Lane theta[3];
    if ((sine2 < kSmallRotation2).all() && (cosine > 0.0).all()) {
        const Lane series = asinOverSineSeries(sine2);
        for (int j = 0; j < 3; ++j) theta[j] = series * s[j];
    } else {
        Eigen::Vector3d perLane[2];
        for (int k = 0; k < 2; ++k) {
            Eigen::Matrix3d turn;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) turn(i, j) = T.m[i][j][k];
            perLane[k] = vectorOfTurn(turn);
        }
        for (int j = 0; j < 3; ++j) theta[j] = lanes(perLane[0][j], perLane[1][j]);
    }
    // J(θ)⁻¹'s coefficient (RightJacobianInverseAction): by its series in lanes, else lane by lane
    const Lane t2 = (theta[0] * theta[0] + theta[1] * theta[1]) + theta[2] * theta[2];
    const Lane c = (t2 < kSmallRotation2).all()
                       ? inverseCoefficientSeries(t2)
                       : lanes(RightJacobianInverseAction::coefficient(t2[0]), RightJacobianInverseAction::coefficient(t2[1]));
    Mat3Lanes Q = T;
    for (int i = 0; i < 3; ++i) Q.m[i][i] = T.m[i][i] + 1.0;
    Lane etaL[3], etaP[3], k[3], stiffness[3];
    for (int j = 0; j < 3; ++j) {
        etaL[j] = lanes(a.etaL[j], b.etaL[j]), etaP[j] = lanes(a.etaP[j], b.etaP[j]);
        k[j] = lanes(a.k[j], b.k[j]), stiffness[j] = lanes(a.c[j], b.c[j]);
    }
    // d = l.Rᵀ ((p.u − l.u + p.turn η_p) − l.turn η_l)
    Lane w[3], d[3], turnedP[3], turnedL[3];
    times(pt, etaP, turnedP);
    times(lt, etaL, turnedL);
    for (int i = 0; i < 3; ++i) w[i] = lanes(pa.u[i], pb.u[i]) - lanes(la.u[i], lb.u[i]) + turnedP[i] - turnedL[i];
    for (int i = 0; i < 3; ++i) d[i] = transposeTimes(lR, i, w);
    // the stresses; τ_Q = J(θ)⁻ᵀ (k θ) = v − θ × v / 2 + c (θ·v θ − |θ|² v)
    Lane rotational[3], translational[3];
    for (int j = 0; j < 3; ++j) rotational[j] = k[j] * theta[j], translational[j] = stiffness[j] * d[j];
    const Lane dot = (theta[0] * rotational[0] + theta[1] * rotational[1]) + theta[2] * rotational[2];
    Lane tauQ[3];
    for (int j = 0; j < 3; ++j)
        tauQ[j] = rotational[j] - 0.5 * crossEntry(theta, rotational, j) + c * (dot * theta[j] - t2 * rotational[j]);
    Lane qtT[3], arm[3];
    for (int i = 0; i < 3; ++i) qtT[i] = transposeTimes(Q, i, translational), arm[i] = d[i] + etaL[i];
    Lane force[3], turnedTau[3];
    times(lR, translational, force);
    times(Q, tauQ, turnedTau);
    Lane onP[3], onL[3], minusForce[3];
    for (int i = 0; i < 3; ++i) {
        onP[i] = -(tauQ[i] + crossEntry(etaP, qtT, i));
        onL[i] = turnedTau[i] + crossEntry(arm, translational, i);
        minusForce[i] = -force[i];
    }
    // each vector's first two entries as one packet: sdeLoads reads them so, and a packet read
    // right after two scalar stores stalls
    auto store = [](const Lane (&x)[3], Eigen::Vector3d& ofA, Eigen::Vector3d& ofB) {
        Lane first, second;
        transposePairs(x[0], x[1], first, second);
        storePair(ofA.data(), first);
        storePair(ofB.data(), second);
        ofA[2] = x[2][0], ofB[2] = x[2][1];
    };
    store(minusForce, wa.onP.force, wb.onP.force);
    store(force, wa.onL.force, wb.onL.force);
    store(onP, wa.onP.torque, wb.onP.torque);
    store(onL, wa.onL.torque, wb.onL.torque);
    return true;
}

}  // namespace rfem
