// The flexible link and its division into rigid finite elements (docs/model.md §2).
//
// A link is a chain of segments along axis 3 of the base frame {r}, from x3 = 0 (the clamped
// end) to L. It is cut into n + 1 rigid finite elements (RFE 0 is clamped to the base and has
// no coordinates) joined by n spring-damping elements (SDEs). n = 0 means a rigid link.
#pragma once

#include <array>
#include <vector>

namespace rfem {

/// One segment of the link: a prismatic beam piece. SI units throughout. The defaults are those
/// of a scene file; the keys a file must give (length, E, G, rho, F, J1, J2, kappa) hold the
/// example's values (docs/model.md §6, segment 1).
struct Segment {
    double length = 1.0;          ///< B, segment length along axis 3 [m]. Example: 8/3.
    double E = 6.8950e10;         ///< Young's modulus [Pa].
    double G = 2.6519e10;         ///< Shear modulus [Pa].
    double rho = 2766.67;         ///< Density [kg/m^3].
    double F = 3.84e-4;           ///< Cross-section area [m^2].
    double J1 = 1.5e-7;           ///< ∫x2² dF, bending about axis 1 (deflection along 2) [m^4].
    double J2 = 1.5e-7;           ///< ∫x1² dF, bending about axis 2 (deflection along 1) [m^4].
    double kappa = 2.2e-7;        ///< Torsion constant κ [m^4].
    double a1 = 1.0;              ///< Shear form factor for shear along axis 1 [-], ≥ 1.
    double a2 = 1.0;              ///< Shear form factor for shear along axis 2 [-], ≥ 1.
    double e = 0.0;               ///< Offset of the bending (shear-centre) axis along axis 2 [m].
    double retardation = 0.0;     ///< Kelvin–Voigt material damping time τ [s]: damper = τ·spring.
};

/// Mass parameters of one RFE in its principal central frame (docs/model.md §2, paper (14)).
struct RigidElement {
    double x3begin = 0.0;  ///< Start of the element along axis 3 [m].
    double x3end = 0.0;    ///< End of the element along axis 3 [m].
    double x3c = 0.0;      ///< Mass centre along axis 3 of {r} [m].
    double h1 = 0.0;       ///< ∫x1² dm [kg m^2].
    double h2 = 0.0;       ///< ∫x2² dm [kg m^2].
    double h3 = 0.0;       ///< ∫(x3 − x3c)² dm [kg m^2].
    double m = 0.0;        ///< Mass h4 [kg].
};

/// One spring-damping element joining RFE l = i − 1 and RFE p = i (docs/model.md §2).
struct SpringDampingElement {
    double x3e = 0.0;                    ///< Position along axis 3 [m].
    std::array<double, 3> etaL{};        ///< SDE point relative to the centre of RFE l [m].
    std::array<double, 3> etaP{};        ///< SDE point relative to the centre of RFE p [m].
    std::array<double, 3> c{};           ///< Translational stiffness c1, c2, c3 [N/m].
    std::array<double, 3> k{};           ///< Rotational stiffness k1, k2, k3 [N m/rad].
    std::array<double, 3> dc{};          ///< Translational damper coefficients [N s/m].
    std::array<double, 3> dk{};          ///< Rotational damper coefficients [N m s/rad].
};

/// The link cut into RFEs 0..n and SDEs 1..n.
struct LinkDivision {
    int n = 0;                                  ///< Number of moving RFEs (= number of SDEs).
    double length = 0.0;                        ///< L = Σ B [m].
    double delta = 0.0;                         ///< Primary division Δ = L / n [m] (0 if n = 0).
    std::vector<RigidElement> elements;         ///< RFEs 0..n (index 0 is clamped to the base).
    std::vector<SpringDampingElement> springs;  ///< springs[i−1] is SDE i, joining RFE i−1 and i.
};

/// Cuts the link into RFEs and SDEs by the general rules of docs/model.md §2: mass parameters
/// integrated piece by piece over segments, spring pieces spanning segment boundaries combined
/// in series. Throws std::invalid_argument for n < 0 or an empty or non-physical segment list.
LinkDivision divideLink(const std::vector<Segment>& segments, int n);

/// Index of the segment containing x3 (start ≤ x3 < end; the last segment includes L).
int segmentAt(const std::vector<Segment>& segments, double x3);

}  // namespace rfem
