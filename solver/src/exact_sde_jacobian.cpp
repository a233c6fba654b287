// With body variations δ (R → R exp([δ]×)) and the stresses σ_d = c d + dc ḋ, σ_θ = k θ + dk θ̇
// (exact_sde.cpp), h = E⁻ᵀσ_θ:
//   F_l = R_l σ_d = −F_p,  τ_l = Q h + (d + η_l) × σ_d,  τ_p = −h − η_p × (Qᵀσ_d),
//   δR_l = R_l[δ_l]×,  δQ = −[δ_l]×Q + Q[δ_p]×,  δd = R_lᵀ(δx_p − δx_l) − Q[η_p]×δ_p + [d + η_l]×δ_l,
//   δθ = E⁻¹(δ_p − Qᵀδ_l),  θ̇ = E⁻¹(w_p − Qᵀw_l),  ḋ = R_lᵀ(v_p − v_l) + Q(w_p × η_p) + (d + η_l) × w_l.
// Every term is differentiated, E⁻¹(θ) included; then to the state's coordinates by
// δ = J(φ) δφ and w = J(φ) φ̇.
#include "exact_sde_jacobian.hpp"

namespace rfem {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

constexpr int kX = 0, kDelta = 3, kV = 6, kW = 9;  // offsets in l's columns; p's follow them

// ∂(E⁻¹(θ) g)/∂θ, or of E⁻ᵀ(θ) g with `transposed`
Mat3 rateMatrixDerivative(const Vec3& theta, const Vec3& g, bool transposed, SdeRotation measure) {
    if (measure == SdeRotation::RotationVector) {
        // E⁻¹ = J⁻¹: d(J⁻¹g) = −J⁻¹ (dJ) J⁻¹g
        const RotationVectorMaps m = rotationVectorMaps(theta);
        if (transposed) return -m.Jinv.transpose() * rightJacobianProductDerivative(m, theta, m.Jinv.transpose() * g, true);
        return -m.Jinv * rightJacobianProductDerivative(m, theta, m.Jinv * g, false);
    }
    const double sb = std::sin(theta[1]), cb = std::cos(theta[1]);
    const double sc = std::sin(theta[2]), cc = std::cos(theta[2]);
    Mat3 D = Mat3::Zero();
    if (!transposed) {
        // E⁻¹g = (p/cb, sc g0 + cc g1, −sb p/cb + g2), p = cc g0 − sc g1
        const double p = cc * g[0] - sc * g[1], pc = -sc * g[0] - cc * g[1];
        D(0, 1) = p * sb / (cb * cb);
        D(2, 1) = -p / (cb * cb);
        D(0, 2) = pc / cb;
        D(1, 2) = p;
        D(2, 2) = -sb * pc / cb;
    } else {
        // E⁻ᵀg = (cc m + sc g1, −sc m + cc g1, g2), m = (g0 − sb g2)/cb
        const double m = (g[0] - sb * g[2]) / cb, mb = (g[0] * sb - g[2]) / (cb * cb);
        D(0, 1) = cc * mb;
        D(1, 1) = -sc * mb;
        D(0, 2) = -sc * m + cc * g[1];
        D(1, 2) = -cc * m - sc * g[1];
    }
    return D;
}

}  // namespace

Mat3 rightJacobianProductDerivative(const RotationVectorMaps& maps, const Vec3& phi, const Vec3& v, bool transposed) {
    // J v = v ∓ a φ×v + b φ×(φ×v) (− for J, + for Jᵀ); a, b functions of |φ|
    const double s = transposed ? 1.0 : -1.0;
    const Vec3 c = phi.cross(v);
    const double pv = phi.dot(v);
    return s * (-maps.a * crossMatrix(v) + maps.aPrimeOverTheta * c * phi.transpose()) +
           maps.b * (phi * v.transpose() + pv * Mat3::Identity() - 2.0 * v * phi.transpose()) +
           maps.bPrimeOverTheta * (phi * pv - v * phi.squaredNorm()) * phi.transpose();
}

namespace {

// The derivative on local columns (x_l, δ_l, v_l, w_l, x_p, δ_p, v_p, w_p), or without dampers,
// whose wrenches do not depend on the rates, on the poses' columns alone (x_l, δ_l, x_p, δ_p):
// half the columns, the same values in those
template <int Columns>
Eigen::Matrix<double, 12, 24> wrenchJacobian(const SpringDampingElement& sde, const ExactSdeEnd& l, const ExactSdeEnd& p,
                                             SdeRotation measure) {
    constexpr bool withDampers = Columns == 24;
    using Local = Eigen::Matrix<double, 3, Columns>;
    constexpr int kP = Columns / 2;  // where p's columns start
    const ElementPose &L = *l.pose, &P = *p.pose;
    const Vec3 etaL = vec(sde.etaL), etaP = vec(sde.etaP);
    const Mat3 Q = L.R.transpose() * P.R, Rlt = L.R.transpose();
    const ExactSdeDeformation def = exactSdeDeformation(sde, L, P, measure);
    const Vec3& theta = def.theta;
    const Vec3& d = def.d;
    const Mat3 Einv = measure == SdeRotation::EulerXyz ? eulerXyzRateMatrix(theta) : rightJacobianInverse(theta);
    const Vec3 dEta = d + etaL;

    // ∂d, ∂θ (poses only)
    Local dd = Local::Zero(), dtheta = Local::Zero();
    dd.template block<3, 3>(0, kX) = -Rlt;
    dd.template block<3, 3>(0, kDelta) = crossMatrix(dEta);
    dd.template block<3, 3>(0, kP + kX) = Rlt;
    dd.template block<3, 3>(0, kP + kDelta) = -Q * crossMatrix(etaP);
    dtheta.template block<3, 3>(0, kDelta) = -Einv * Q.transpose();
    dtheta.template block<3, 3>(0, kP + kDelta) = Einv;

    Vec3 sigmaD = vec(sde.c).cwiseProduct(d), sigmaT = vec(sde.k).cwiseProduct(theta);
    Local dSigmaD = vec(sde.c).asDiagonal() * dd, dSigmaT = vec(sde.k).asDiagonal() * dtheta;
    if constexpr (withDampers) {
        const Vec3 &wl = l.velocity.w, &wp = p.velocity.w;
        const Vec3 g = wp - Q.transpose() * wl;
        const Vec3 dv = p.velocity.v - l.velocity.v;
        const Vec3 s = wp.cross(etaP);
        const Vec3 thetaRate = Einv * g;
        const Vec3 dRate = Rlt * dv + Q * s + dEta.cross(wl);
        // ∂θ̇: through θ, through Qᵀ, and the rates
        Local dThetaRate = rateMatrixDerivative(theta, g, false, measure) * dtheta;
        dThetaRate.template block<3, 3>(0, kDelta) += Einv * Q.transpose() * crossMatrix(wl);
        dThetaRate.template block<3, 3>(0, kP + kDelta) -= Einv * crossMatrix(Q.transpose() * wl);
        dThetaRate.template block<3, 3>(0, kW) += -Einv * Q.transpose();
        dThetaRate.template block<3, 3>(0, kP + kW) += Einv;
        // ∂ḋ
        Local dDRate = -crossMatrix(wl) * dd;
        dDRate.template block<3, 3>(0, kDelta) += crossMatrix(Rlt * dv) + crossMatrix(Q * s);
        dDRate.template block<3, 3>(0, kP + kDelta) -= Q * crossMatrix(s);
        dDRate.template block<3, 3>(0, kV) += -Rlt;
        dDRate.template block<3, 3>(0, kP + kV) += Rlt;
        dDRate.template block<3, 3>(0, kP + kW) += -Q * crossMatrix(etaP);
        dDRate.template block<3, 3>(0, kW) += crossMatrix(dEta);
        sigmaD += vec(sde.dc).cwiseProduct(dRate);
        sigmaT += vec(sde.dk).cwiseProduct(thetaRate);
        dSigmaD += vec(sde.dc).asDiagonal() * dDRate;
        dSigmaT += vec(sde.dk).asDiagonal() * dThetaRate;
    }
    const Vec3 h = Einv.transpose() * sigmaT;
    const Local dh = rateMatrixDerivative(theta, sigmaT, true, measure) * dtheta + Einv.transpose() * dSigmaT;

    Eigen::Matrix<double, 12, Columns> local;
    auto dFl = local.template block<3, Columns>(0, 0);
    auto dTl = local.template block<3, Columns>(3, 0);
    auto dFp = local.template block<3, Columns>(6, 0);
    auto dTp = local.template block<3, Columns>(9, 0);
    dFl = L.R * dSigmaD;
    dFl.template block<3, 3>(0, kDelta) -= L.R * crossMatrix(sigmaD);
    dFp = -dFl;
    dTl = Q * dh + crossMatrix(dEta) * dSigmaD - crossMatrix(sigmaD) * dd;
    dTl.template block<3, 3>(0, kDelta) += crossMatrix(Q * h);
    dTl.template block<3, 3>(0, kP + kDelta) -= Q * crossMatrix(h);
    const Mat3 etaPx = crossMatrix(etaP);
    dTp = -dh - etaPx * (Q.transpose() * dSigmaD);
    dTp.template block<3, 3>(0, kDelta) += etaPx * Q.transpose() * crossMatrix(sigmaD);
    dTp.template block<3, 3>(0, kP + kDelta) -= etaPx * crossMatrix(Q.transpose() * sigmaD);

    // to the state: ∂/∂φ = ∂/∂δ J + ∂/∂w ∂(Jφ̇)/∂φ, ∂/∂φ̇ = ∂/∂w J (the clamp: J = I, no rates)
    Eigen::Matrix<double, 12, 24> out;
    if constexpr (withDampers) {
        out = local;
    } else {
        out.setZero();  // no rates: the columns of u̇, φ̇ stay zero
        for (int o : {0, kP}) {
            out.block<12, 3>(0, 2 * o + kX) = local.template block<12, 3>(0, o + kX);
            out.block<12, 3>(0, 2 * o + kDelta) = local.template block<12, 3>(0, o + kDelta);
        }
    }
    for (int e = 0; e < 2; ++e) {
        const ExactSdeEnd& end = e == 0 ? l : p;
        if (end.maps == nullptr) continue;
        const int o = e == 0 ? 0 : kP, o24 = e == 0 ? 0 : 12;
        if constexpr (withDampers) {
            const Mat3 dW = rightJacobianProductDerivative(*end.maps, end.phi, end.phidot, false);
            out.block<12, 3>(0, o24 + kDelta) =
                local.template block<12, 3>(0, o + kDelta) * end.maps->J + local.template block<12, 3>(0, o + kW) * dW;
            out.block<12, 3>(0, o24 + kW) = local.template block<12, 3>(0, o + kW) * end.maps->J;
        } else {
            out.block<12, 3>(0, o24 + kDelta) = local.template block<12, 3>(0, o + kDelta) * end.maps->J;
        }
    }
    return out;
}

}  // namespace

Eigen::Matrix<double, 12, 24> exactSdeWrenchJacobian(const SpringDampingElement& sde, const ExactSdeEnd& l,
                                                     const ExactSdeEnd& p, bool withDampers, SdeRotation measure) {
    return withDampers ? wrenchJacobian<24>(sde, l, p, measure) : wrenchJacobian<12>(sde, l, p, measure);
}

}  // namespace rfem
