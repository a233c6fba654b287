// The energies of a state whose out-of-plane coordinates are zero (model.coordinates = "planar"):
// Model::energies with those entries of (5) left out, so that the output samples of a planar
// run cost what its in-plane state does. Equal to energies() up to round-off on such a state
// (tests/solver/planar_coordinates_test.cpp).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rfem/model.hpp"

namespace rfem {

Energies Model::inPlaneEnergies(double t, const double* y, int normalAxis) const {
    if (normalAxis != 0 && normalAxis != 1) return energies(t, y);
    if (def_.variant == Variant::Exact) return planarExactEnergies(t, y, normalAxis);  // planar_exact.cpp
    Energies e;
    const BasePose base = basePose(t);
    const Eigen::Matrix3d R0 = base.A0.topLeftCorner<3, 3>(), R0dot = base.A0dot.topLeftCorner<3, 3>();
    // in-plane: the translation a (x1 or x2) and x3, the rotation about the normal k. Column j of
    // R [[φ_k e_k]×] is φ_k R (e_k × e_j): e_1 × e_0 = −e_2, e_1 × e_2 = e_0 (normal axis 1), and
    // e_0 × e_1 = e_2, e_0 × e_2 = −e_1 (normal axis 0)
    const int a = normalAxis == 1 ? 0 : 1, k = normalAxis;
    const double sign1 = k == 1 ? -1.0 : 1.0, sign2 = -sign1;
    // so for both normals Ḃ's column a is Ṙ0_a ± (φ Ṙ0_2 + φ̇ R0_2),
    // column 2 is Ṙ0_2 ∓ (φ Ṙ0_a + φ̇ R0_a), column k is unchanged, and the translation rate is
    // ṫ + (x3c + x3) Ṙ0_2 + x_a Ṙ0_a + ẋ_a R0_a + ẋ3 R0_2
    const Eigen::Vector3d translation = base.A0dot.block<3, 1>(0, 3);
    const Eigen::Vector3d Pa = R0dot.col(a), P2 = R0dot.col(2), Ra = R0.col(a), R2 = R0.col(2);
    const double unturned = R0dot.col(k).squaredNorm();  // column k's |.|², the same for every RFE
    for (int i = 0; i <= div_.n; ++i) {
        const RigidElement& el = div_.elements[i];
        const double hA = a == 0 ? el.h1 : el.h2, hK = k == 1 ? el.h2 : el.h1;
        Eigen::Vector3d u1 = Pa, u2 = P2, u3 = translation + el.x3c * P2;
        if (i > 0) {
            const double* q = y + 12 * (i - 1);
            const double* v = q + 6;
            const double phi = q[3 + k], rate = v[3 + k];
            u1 += (sign1 * phi) * P2 + (sign1 * rate) * R2;
            u2 += (sign2 * phi) * Pa + (sign2 * rate) * Ra;
            u3 += q[a] * Pa + q[2] * P2 + v[a] * Ra + v[2] * R2;
        }
        e.kinetic += 0.5 * (hA * u1.squaredNorm() + el.h3 * u2.squaredNorm() + hK * unturned + el.m * u3.squaredNorm());
    }
    // the SDEs: Δx + φ_P (e_k × η_P) − φ_L (e_k × η_L) (34), and the turn Δφ about e_k; e_k × η is
    // (η3, 0, −η1) for k = 1 and (0, −η3, η2) for k = 0: its entries along a and 2
    auto armA = [&](const std::array<double, 3>& eta) { return k == 1 ? eta[2] : -eta[2]; };
    auto arm2 = [&](const std::array<double, 3>& eta) { return k == 1 ? -eta[0] : eta[1]; };
    for (int i = 1; i <= div_.n; ++i) {
        const SpringDampingElement& s = div_.springs[i - 1];
        const double* qP = y + 12 * (i - 1);
        double phiP = qP[3 + k], da = qP[a] + phiP * armA(s.etaP), d2 = qP[2] + phiP * arm2(s.etaP), dphi = phiP;
        if (i > 1) {
            const double* qL = qP - 12;
            const double phiL = qL[3 + k];
            da -= qL[a] + phiL * armA(s.etaL), d2 -= qL[2] + phiL * arm2(s.etaL), dphi -= phiL;
        }
        e.elastic += 0.5 * (s.c[a] * da * da + s.c[2] * d2 * d2 + s.k[k] * dphi * dphi);
    }
    return e;
}

}  // namespace rfem
