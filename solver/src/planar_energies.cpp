// The energies of a state whose out-of-plane coordinates are zero (model.coordinates = "planar"):
// Model::energies with those entries of (5) left out, so that the output samples of a planar
// run cost what its in-plane state does. Equal to energies() up to round-off on such a state
// (tests/solver/planar_coordinates_test.cpp).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rfem/model.hpp"

namespace rfem {

Energies Model::inPlaneEnergies(double t, const double* y, int normalAxis) const {
    if (def_.variant == Variant::Exact || (normalAxis != 0 && normalAxis != 1)) return energies(t, y);
    Energies e;
    const BasePose base = basePose(t);
    const Eigen::Matrix3d R0 = base.A0.topLeftCorner<3, 3>(), R0dot = base.A0dot.topLeftCorner<3, 3>();
    // in-plane: the translation a (x1 or x2) and x3, the rotation about the normal k. Column j of
    // R [[φ_k e_k]×] is φ_k R (e_k × e_j): e_1 × e_0 = −e_2, e_1 × e_2 = e_0 (normal axis 1), and
    // e_0 × e_1 = e_2, e_0 × e_2 = −e_1 (normal axis 0)
    const int a = normalAxis == 1 ? 0 : 1, k = normalAxis;
    const int j1 = k == 1 ? 0 : 1, c1 = 2;           // column j1 gets ± φ R.col(c1)
    const int j2 = 2, c2 = k == 1 ? 0 : 1;           // column j2 gets ± φ R.col(c2)
    const double sign1 = k == 1 ? -1.0 : 1.0, sign2 = -sign1;
    // Ḃ's column j1 = Ṙ0_j1 ± (φ Ṙ0_c1 + φ̇ R0_c1), column j2 likewise, column k unchanged, and
    // the translation rate ṫ + (x3c + x3) Ṙ0_2 + x_a Ṙ0_a + ẋ_a R0_a + ẋ3 R0_2
    const Eigen::Vector3d translation = base.A0dot.block<3, 1>(0, 3);
    const double unturned = R0dot.col(k).squaredNorm();  // column k's |.|², the same for every RFE
    for (int i = 0; i <= div_.n; ++i) {
        const RigidElement& el = div_.elements[i];
        const double H[3] = {el.h1, el.h2, el.h3};
        Eigen::Vector3d u1 = R0dot.col(j1), u2 = R0dot.col(j2), u3 = translation + el.x3c * R0dot.col(2);
        if (i > 0) {
            const double* q = y + 12 * (i - 1);
            const double* v = q + 6;
            const double phi = q[3 + k], rate = v[3 + k];
            u1 += sign1 * (phi * R0dot.col(c1) + rate * R0.col(c1));
            u2 += sign2 * (phi * R0dot.col(c2) + rate * R0.col(c2));
            u3 += q[a] * R0dot.col(a) + q[2] * R0dot.col(2) + v[a] * R0.col(a) + v[2] * R0.col(2);
        }
        e.kinetic += 0.5 * (H[j1] * u1.squaredNorm() + H[j2] * u2.squaredNorm() + H[k] * unturned + el.m * u3.squaredNorm());
    }
    // the SDEs: Δx + φ_P (e_k × η_P) − φ_L (e_k × η_L) (34), and the turn Δφ about e_k
    const Eigen::Vector3d normal = Eigen::Vector3d::Unit(k);
    for (int i = 1; i <= div_.n; ++i) {
        const SpringDampingElement& s = div_.springs[i - 1];
        const double* qP = y + 12 * (i - 1);
        const double* qL = i > 1 ? qP - 12 : nullptr;
        const Eigen::Vector3d armP = normal.cross(Eigen::Vector3d(s.etaP[0], s.etaP[1], s.etaP[2]));
        Eigen::Vector3d dx = qP[3 + k] * armP;
        dx[a] += qP[a], dx[2] += qP[2];
        double dphi = qP[3 + k];
        if (qL) {
            const Eigen::Vector3d armL = normal.cross(Eigen::Vector3d(s.etaL[0], s.etaL[1], s.etaL[2]));
            dx -= qL[3 + k] * armL;
            dx[a] -= qL[a], dx[2] -= qL[2];
            dphi -= qL[3 + k];
        }
        e.elastic += 0.5 * (s.c[0] * dx[0] * dx[0] + s.c[1] * dx[1] * dx[1] + s.c[2] * dx[2] * dx[2] + s.k[k] * dphi * dphi);
    }
    return e;
}

}  // namespace rfem
