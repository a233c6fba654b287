// The energies of a state whose out-of-plane coordinates are zero (model.coordinates = "planar"):
// Model::energies with those entries of (5) left out, so that the output samples of a planar
// run cost what its in-plane state does. Equal to energies() up to round-off on such a state
// (tests/solver/planar_coordinates_test.cpp).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rfem/model.hpp"

namespace rfem {
namespace {

// About normal axis k (0 or 1) of {r}, known at compile time, in one pass over the RFEs: the
// in-plane translation a (x1 or x2) and x3, the rotation about the normal k. Column j of
// R [[φ_k e_k]×] is φ_k R (e_k × e_j): e_1 × e_0 = −e_2, e_1 × e_2 = e_0 (normal axis 1), and
// e_0 × e_1 = e_2, e_0 × e_2 = −e_1 (normal axis 0). So for both normals Ḃ's column a is
// Ṙ0_a ± (φ Ṙ0_2 + φ̇ R0_2), column 2 is Ṙ0_2 ∓ (φ Ṙ0_a + φ̇ R0_a), column k is unchanged, and
// the translation rate is ṫ + (x3c + x3) Ṙ0_2 + x_a Ṙ0_a + ẋ_a R0_a + ẋ3 R0_2. Their lengths are
// taken in the base's axes (R0ᵀ keeps them): there R0_j is e_j and Ṙ0_j is column j of
// W = R0ᵀṘ0, so the φ̇ and ẋ terms are single entries.
template <int k>
Energies energiesAbout(const LinkDivision& div, const BasePose& base, const double* y) {
    constexpr int a = k == 1 ? 0 : 1;
    constexpr double sign1 = k == 1 ? -1.0 : 1.0, sign2 = -sign1;
    Energies e;
    const Eigen::Matrix3d R0 = base.A0.topLeftCorner<3, 3>(), R0dot = base.A0dot.topLeftCorner<3, 3>();
    const Eigen::Matrix3d W = R0.transpose() * R0dot;
    const Eigen::Vector3d translation = R0.transpose() * base.A0dot.block<3, 1>(0, 3);
    const Eigen::Vector3d Wa = W.col(a), W2 = W.col(2), W2s = sign1 * W.col(2), Was = sign2 * W.col(a);
    const double unturned = R0dot.col(k).squaredNorm();  // column k's |.|², the same for every RFE
    auto hOf = [](const RigidElement& el, int axis) { return axis == 0 ? el.h1 : el.h2; };
    {  // the clamp, RFE 0
        const RigidElement& el = div.elements[0];
        const Eigen::Vector3d u3 = translation + el.x3c * W2;
        e.kinetic += 0.5 * (hOf(el, a) * Wa.squaredNorm() + el.h3 * W2.squaredNorm() + hOf(el, k) * unturned +
                            el.m * u3.squaredNorm());
    }
    // the SDEs: Δx + φ_P (e_k × η_P) − φ_L (e_k × η_L) (34), and the turn Δφ about e_k; e_k × η is
    // (η3, 0, −η1) for k = 1 and (0, −η3, η2) for k = 0: its entries along a and 2
    auto armA = [](const std::array<double, 3>& eta) { return k == 1 ? eta[2] : -eta[2]; };
    auto arm2 = [](const std::array<double, 3>& eta) { return k == 1 ? -eta[0] : eta[1]; };
    for (int i = 1; i <= div.n; ++i) {
        const RigidElement& el = div.elements[i];
        const double* q = y + 12 * (i - 1);
        const double* v = q + 6;
        const double phi = q[3 + k], rate = v[3 + k];
        // by components in scalars (an Eigen vector updated in one entry goes through memory,
        // and its next packed read stalls)
        const double along2 = el.x3c + q[2];
        double u1[3], u2[3], u3[3];
        for (int c = 0; c < 3; ++c) {
            u1[c] = Wa[c] + phi * W2s[c];
            u2[c] = W2[c] + phi * Was[c];
            u3[c] = translation[c] + along2 * W2[c] + q[a] * Wa[c];
        }
        u1[2] += sign1 * rate, u2[a] += sign2 * rate;
        u3[a] += v[a], u3[2] += v[2];
        double u1Squared = 0.0, u2Squared = 0.0, u3Squared = 0.0;
        for (int c = 0; c < 3; ++c) u1Squared += u1[c] * u1[c], u2Squared += u2[c] * u2[c], u3Squared += u3[c] * u3[c];
        e.kinetic += 0.5 * (hOf(el, a) * u1Squared + el.h3 * u2Squared + hOf(el, k) * unturned + el.m * u3Squared);
        const SpringDampingElement& s = div.springs[i - 1];
        double da = q[a] + phi * armA(s.etaP), d2 = q[2] + phi * arm2(s.etaP), dphi = phi;
        if (i > 1) {
            const double* qL = q - 12;
            const double phiL = qL[3 + k];
            da -= qL[a] + phiL * armA(s.etaL), d2 -= qL[2] + phiL * arm2(s.etaL), dphi -= phiL;
        }
        e.elastic += 0.5 * (s.c[a] * da * da + s.c[2] * d2 * d2 + s.k[k] * dphi * dphi);
    }
    return e;
}

}  // namespace

Energies Model::inPlaneEnergies(double t, const double* y, int normalAxis) const {
    if (normalAxis != 0 && normalAxis != 1) return energies(t, y);
    if (def_.variant == Variant::Exact) return planarExactEnergies(t, y, normalAxis);  // planar_exact.cpp
    const BasePose base = basePose(t);
    return normalAxis == 1 ? energiesAbout<1>(div_, base, y) : energiesAbout<0>(div_, base, y);
}

}  // namespace rfem
