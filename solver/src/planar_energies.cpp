// The energies of a state whose out-of-plane coordinates are zero (model.coordinates = "planar"):
// Model::energies with those entries of (5) left out, so that the output samples of a planar
// run cost what its in-plane state does. Equal to energies() up to round-off on such a state
// (tests/solver/planar_coordinates_test.cpp).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <type_traits>

#include "packet_pair.hpp"
#include "rfem/model.hpp"

namespace rfem {
namespace {

inline double zeroLike(double) { return 0.0; }
inline Pair zeroLike(const Pair&) { return Pair::Zero(); }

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
    // h1 or h2 of an RFE, the second moment of its mass along axis 0 or 1
    auto hOf = [](int axis) { return axis == 0 ? &RigidElement::h1 : &RigidElement::h2; };
    {  // the clamp, RFE 0
        const RigidElement& el = div.elements[0];
        const Eigen::Vector3d u3 = translation + el.x3c * W2;
        e.kinetic += 0.5 * (el.*hOf(a) * Wa.squaredNorm() + el.h3 * W2.squaredNorm() + el.*hOf(k) * unturned +
                            el.m * u3.squaredNorm());
    }
    // the SDEs: Δx + φ_P (e_k × η_P) − φ_L (e_k × η_L) (34), and the turn Δφ about e_k; e_k × η is
    // (η3, 0, −η1) for k = 1 and (0, −η3, η2) for k = 0: its entries along a and 2 (sdeAddress)
    // RFE i's kinetic and elastic terms (SDE i, between RFE i − 1 and RFE i), in scalars or two
    // RFEs at a time in SSE packets (every output sample of a planar run does this): the same
    // operations in the same order per RFE, the RFEs' sums in two lanes
    auto terms = [&](auto& kinetic, auto& elastic, auto load, auto field, auto fieldL, auto phiL, auto qLa, auto qL2) {
        using T = std::decay_t<decltype(kinetic)>;
        const T phi = load(3 + k), rate = load(9 + k), qa = load(a), q2 = load(2);
        const T along2 = field(&RigidElement::x3c) + q2;
        T u1Squared = zeroLike(phi), u2Squared = u1Squared, u3Squared = u1Squared;
        for (int c = 0; c < 3; ++c) {
            T u1 = Wa[c] + phi * W2s[c], u2 = W2[c] + phi * Was[c];
            T u3 = translation[c] + along2 * W2[c] + qa * Wa[c];
            if (c == 2) u1 = u1 + sign1 * rate, u3 = u3 + load(8);
            if (c == a) u2 = u2 + sign2 * rate, u3 = u3 + load(6 + a);
            u1Squared = u1Squared + u1 * u1, u2Squared = u2Squared + u2 * u2, u3Squared = u3Squared + u3 * u3;
        }
        kinetic = kinetic + 0.5 * (field(hOf(a)) * u1Squared + field(&RigidElement::h3) * u2Squared +
                                   field(hOf(k)) * unturned +
                                   field(&RigidElement::m) * u3Squared);
        T da = qa + phi * fieldL(0), d2 = q2 + phi * fieldL(1), dphi = phi;
        da = da - (qLa + phiL * fieldL(2)), d2 = d2 - (qL2 + phiL * fieldL(3)), dphi = dphi - phiL;
        elastic = elastic + 0.5 * (fieldL(4) * da * da + fieldL(5) * d2 * d2 + fieldL(6) * dphi * dphi);
    };
    // SDE i's arms and stiffnesses: (e_k × η_P)_a, (e_k × η_P)_2, the same of η_L, c_a, c_2, k_k,
    // each as the address of an entry and its sign (±1: exact), so that two SDEs' make a packet
    // loaded from memory
    constexpr double armSign = k == 1 ? 1.0 : -1.0;
    constexpr double sdeSign[7] = {armSign, -armSign, armSign, -armSign, 1.0, 1.0, 1.0};
    auto sdeAddress = [&](int i, int f) -> const double* {
        const SpringDampingElement& s = div.springs[i - 1];
        switch (f) {
            case 0: return &s.etaP[2];
            case 1: return &s.etaP[k == 1 ? 0 : 1];
            case 2: return &s.etaL[2];
            case 3: return &s.etaL[k == 1 ? 0 : 1];
            case 4: return &s.c[a];
            case 5: return &s.c[2];
            default: return &s.k[k];
        }
    };
    static const double zero = 0.0;
    Pair kinetic = Pair::Zero(), elastic = Pair::Zero();
    int i = 1;
    for (; i + 1 <= div.n; i += 2) {  // RFEs i, i + 1 in lanes 0, 1
        const double* q0 = y + 12 * (i - 1);
        const double* q1 = q0 + 12;
        const double* qL = i > 1 ? q0 - 12 : nullptr;  // RFE i − 1 (none before RFE 1: the clamp)
        auto load = [&](int j) { return gatherPair(q0 + j, q1 + j); };
        auto field = [&](double RigidElement::*f) { return gatherPair(&(div.elements[i].*f), &(div.elements[i + 1].*f)); };
        auto fieldL = [&](int f) -> Pair { return sdeSign[f] * gatherPair(sdeAddress(i, f), sdeAddress(i + 1, f)); };
        auto before = [&](int j) { return gatherPair(qL ? qL + j : &zero, q0 + j); };
        const Pair phiL = before(3 + k), qLa = before(a), qL2 = before(2);
        terms(kinetic, elastic, load, field, fieldL, phiL, qLa, qL2);
    }
    e.kinetic += kinetic[0] + kinetic[1], e.elastic += elastic[0] + elastic[1];
    if (i == div.n) {  // an odd count's last RFE
        const double* q = y + 12 * (i - 1);
        const double* qL = i > 1 ? q - 12 : nullptr;
        auto load = [&](int j) { return q[j]; };
        auto field = [&](double RigidElement::*f) { return div.elements[i].*f; };
        auto fieldL = [&](int f) { return sdeSign[f] * *sdeAddress(i, f); };
        terms(e.kinetic, e.elastic, load, field, fieldL, qL ? qL[3 + k] : 0.0, qL ? qL[a] : 0.0, qL ? qL[2] : 0.0);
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
