// Fields along the flexible link that the 3D view colours it by, from the SDE forces: each SDE
// carries the internal forces and moments at its cut x3e (its springs' c ⊙ Δx and k ⊙ Δφ, the
// linearised deformation (34) of MODEL.md; for the exact variant an approximation to first
// order). No GL.
#pragma once

#include <string>
#include <vector>

#include "rfem/model.hpp"

namespace rfem::render {

enum class LinkField { None, BendingMoment, Twist, AxialForce, StrainEnergy };

/// "none", "bending", "twist", "axial", "energy". Returns "" if valid, else why not.
std::string parseLinkField(const std::string& text, LinkField& out);
/// "bending moment", ...; and the unit, "N m", "N m", "N", "J".
const char* linkFieldName(LinkField field);
const char* linkFieldUnit(LinkField field);

/// The field at SDEs 1..n (n values, index i−1 for SDE i) for coordinates q (6n):
///   bending moment  |(k1 Δφ1, k2 Δφ2)| [N m] (both planes; ≥ 0),
///   twist           k3 Δφ3 [N m] (signed torque about the link's axis),
///   axial force     c3 Δx3 [N] (tension > 0: the centrifugal stiffening of a spinning link),
///   strain energy   ½ (Σ c Δx² + Σ k Δφ²) [J].
std::vector<double> sdeFieldValues(const Model& model, const double* q, LinkField field);

/// Colour of `value` on the colour map in use (assets/colormap.csv: blue, cyan, yellow, orange,
/// red, all light enough for the dark background) over [lo, hi], RGB in [0, 1].
void fieldColor(double value, double lo, double hi, float rgb[3]);

}  // namespace rfem::render
