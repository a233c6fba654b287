// The energies of a state whose out-of-plane coordinates are zero (model.coordinates = "planar"):
// Model::energies with those entries of (5) left out, so that the output samples of a planar
// run cost what its in-plane state does. Equal to energies() up to round-off on such a state
// (tests/solver/planar_coordinates_test.cpp).
#include <Eigen/Core>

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
    auto addTurn = [&](Eigen::Matrix<double, 3, 4>& B, const Eigen::Matrix3d& R, const double* x) {
        const double phi = x[3 + k];
        B.col(j1) += (sign1 * phi) * R.col(c1);
        B.col(j2) += (sign2 * phi) * R.col(c2);
        B.col(3) += x[a] * R.col(a) + x[2] * R.col(2);
    };
    for (int i = 0; i <= div_.n; ++i) {
        const RigidElement& el = div_.elements[i];
        Eigen::Matrix<double, 3, 4> Bdot = base.A0dot.topRows<3>();
        Bdot.col(3) += Bdot.col(2) * el.x3c;
        if (i > 0) {
            const double* q = y + 12 * (i - 1);
            addTurn(Bdot, R0dot, q);
            addTurn(Bdot, R0, q + 6);
        }
        const Eigen::Vector4d H(el.h1, el.h2, el.h3, el.m);
        e.kinetic += 0.5 * Bdot.colwise().squaredNorm().dot(H.transpose());  // ½ tr(Ḃ H Ḃᵀ)
    }
    for (int i = 1; i <= div_.n; ++i) {
        const SpringDampingElement& s = div_.springs[i - 1];
        const double* qL = i > 1 ? y + 12 * (i - 2) : nullptr;
        const double* qP = y + 12 * (i - 1);
        const SdeDeformation d = sdeDeformation(s, qL, qP);
        for (int j = 0; j < 3; ++j)
            e.elastic += 0.5 * (s.c[j] * d.dx[j] * d.dx[j] + s.k[j] * d.dphi[j] * d.dphi[j]);
    }
    return e;
}

}  // namespace rfem
