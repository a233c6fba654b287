// Generalised forces of one SDE, (32)–(35) of the paper (docs/model.md §4).
//
// The SDE point, as a point of RFE i ∈ {l, p}, is linearised (34): x^e = u + η + x + φ × η, so
// Δx = (x_p + φ_p × η_p) − (x_l + φ_l × η_l) and Δφ = φ_p − φ_l. The forces use the derivatives
// ∂x^e/∂φ of (35), which keep first-order φ terms: J = J0 + J1(φ). The J0 part gives K q, the
// J1 part the quadratic vector Ω(q).
#include <Eigen/Dense>

#include "rfem/model.hpp"

namespace rfem {
namespace {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

// J0[k][j] = ∂(φ × η)_k/∂φ_j = −[η]×
Mat3 linearJacobian(const std::array<double, 3>& e) {
    Mat3 J;
    J << 0.0, e[2], -e[1],
         -e[2], 0.0, e[0],
         e[1], -e[0], 0.0;
    return J;
}

// J1(φ): the first-order φ terms of (35), ∂x^e_k/∂φ_j
Mat3 quadraticJacobian(const std::array<double, 3>& e, const Vec3& f) {
    Mat3 J;
    J << 0.0, -f[1] * e[0], -f[2] * e[0],
         -f[0] * e[1] + f[1] * e[0], f[0] * e[0], -f[2] * e[1],
         -f[0] * e[2] + f[2] * e[0], -f[1] * e[2] + f[2] * e[1], f[0] * e[0] + f[1] * e[1];
    return J;
}

// G(s) = ∂(J1(φ)ᵀ s)/∂φ, constant in φ since J1 is linear in φ
Mat3 quadraticJacobianGradient(const std::array<double, 3>& e, const Vec3& s) {
    Mat3 G;
    G << -s[1] * e[1] - s[2] * e[2], s[1] * e[0], s[2] * e[0],
         s[1] * e[0], -s[0] * e[0] - s[2] * e[2], s[2] * e[1],
         s[2] * e[0], s[2] * e[1], -s[0] * e[0] - s[1] * e[1];
    return G;
}

struct SdeKinematics {
    Vec3 xl, fl, xp, fp;  // translations and rotations of l and p
    Mat3 J0l, J0p;
    Vec3 dx, dphi;
};

SdeKinematics kinematics(const SpringDampingElement& sde, const double* qL, const double* qP) {
    SdeKinematics s;
    s.xl = qL ? Vec3(qL[0], qL[1], qL[2]) : Vec3::Zero();
    s.fl = qL ? Vec3(qL[3], qL[4], qL[5]) : Vec3::Zero();
    s.xp = Vec3(qP[0], qP[1], qP[2]);
    s.fp = Vec3(qP[3], qP[4], qP[5]);
    s.J0l = linearJacobian(sde.etaL);
    s.J0p = linearJacobian(sde.etaP);
    s.dx = (s.xp + s.J0p * s.fp) - (s.xl + s.J0l * s.fl);
    s.dphi = s.fp - s.fl;
    return s;
}

}  // namespace

SdeDeformation sdeDeformation(const SpringDampingElement& sde, const double* qL, const double* qP) {
    const Vec3 xp(qP[0], qP[1], qP[2]), fp(qP[3], qP[4], qP[5]);
    const Vec3 xl = qL ? Vec3(qL[0], qL[1], qL[2]) : Vec3::Zero();
    const Vec3 fl = qL ? Vec3(qL[3], qL[4], qL[5]) : Vec3::Zero();
    const Vec3 etaL(sde.etaL[0], sde.etaL[1], sde.etaL[2]), etaP(sde.etaP[0], sde.etaP[1], sde.etaP[2]);
    return {(xp + fp.cross(etaP)) - (xl + fl.cross(etaL)), fp - fl};  // (34): J0 φ = φ × η
}

namespace {

// J1(φ)ᵀ s, the transpose of quadraticJacobian(e, f) applied to s, written out
Vec3 quadraticJacobianTransposed(const std::array<double, 3>& e, const Vec3& f, const Vec3& s) {
    return Vec3((-f[0] * e[1] + f[1] * e[0]) * s[1] + (-f[0] * e[2] + f[2] * e[0]) * s[2],
                -f[1] * e[0] * s[0] + f[0] * e[0] * s[1] + (-f[1] * e[2] + f[2] * e[1]) * s[2],
                -f[2] * e[0] * s[0] - f[2] * e[1] * s[1] + (f[0] * e[0] + f[1] * e[1]) * s[2]);
}

Vec3 asVector(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }

}  // namespace

SdeForce sdeForce(const SpringDampingElement& sde, const std::array<double, 3>& c,
                  const std::array<double, 3>& k, const double* qL, const double* qP,
                  bool withOmega) {
    // every right-hand side calls this once per SDE, so the products with J0 = −[η]× are written
    // as cross products: J0 φ = φ × η and J0ᵀ s = η × s
    const Vec3 etaL = asVector(sde.etaL), etaP = asVector(sde.etaP);
    const Vec3 xp(qP[0], qP[1], qP[2]), fp(qP[3], qP[4], qP[5]);
    const Vec3 xl = qL ? Vec3(qL[0], qL[1], qL[2]) : Vec3::Zero();
    const Vec3 fl = qL ? Vec3(qL[3], qL[4], qL[5]) : Vec3::Zero();
    const Vec3 dx = (xp + fp.cross(etaP)) - (xl + fl.cross(etaL));
    const Vec3 sx = asVector(c).cwiseProduct(dx);        // c_j Δx_j
    const Vec3 sf = asVector(k).cwiseProduct(fp - fl);   // k_j Δφ_j
    Vec3 onP = etaP.cross(sx), onL = etaL.cross(sx);     // J0ᵀ c∘Δx
    if (withOmega) {
        onP += quadraticJacobianTransposed(sde.etaP, fp, sx);
        onL += quadraticJacobianTransposed(sde.etaL, fl, sx);
    }
    SdeForce out;
    out.onP << sx, sf + onP;     // (32)
    out.onL << -sx, -sf - onL;   // (33)
    return out;
}

Eigen::Matrix<double, 12, 12> sdeTangent(const SpringDampingElement& sde,
                                         const std::array<double, 3>& c,
                                         const std::array<double, 3>& k, const double* qL,
                                         const double* qP, bool withOmega) {
    const SdeKinematics s = kinematics(sde, qL, qP);
    const Mat3 C = Vec3(c[0], c[1], c[2]).asDiagonal();
    const Mat3 Kd = Vec3(k[0], k[1], k[2]).asDiagonal();
    Mat3 Jl = s.J0l, Jp = s.J0p, Gl = Mat3::Zero(), Gp = Mat3::Zero();
    if (withOmega) {
        const Vec3 sx = C * s.dx;
        Jl += quadraticJacobian(sde.etaL, s.fl);
        Jp += quadraticJacobian(sde.etaP, s.fp);
        Gl = quadraticJacobianGradient(sde.etaL, sx);
        Gp = quadraticJacobianGradient(sde.etaP, sx);
    }
    // ∂(c∘Δx)/∂[x_l, φ_l, x_p, φ_p] = [−C, −C J0_l, C, C J0_p]
    Eigen::Matrix<double, 3, 12> dsx;
    dsx << -C, -C * s.J0l, C, C * s.J0p;
    Eigen::Matrix<double, 3, 12> dsf = Eigen::Matrix<double, 3, 12>::Zero();
    dsf.block<3, 3>(0, 3) = -Kd;
    dsf.block<3, 3>(0, 9) = Kd;

    Eigen::Matrix<double, 12, 12> T;
    T.block<3, 12>(0, 0) = -dsx;
    T.block<3, 12>(3, 0) = -dsf - Jl.transpose() * dsx;
    T.block<3, 3>(3, 3) -= Gl;
    T.block<3, 12>(6, 0) = dsx;
    T.block<3, 12>(9, 0) = dsf + Jp.transpose() * dsx;
    T.block<3, 3>(9, 9) += Gp;
    return T;
}

}  // namespace rfem
