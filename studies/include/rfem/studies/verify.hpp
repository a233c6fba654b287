// `rfem verify`: the scene's link against beam theory as the division is refined. For the link
// clamped at rest (no base motion, no gravity, no loads of the scene): the static tip deflection
// under a unit tip force along axes 1 and 2 and under a unit tip moment about axes 2 and 1, and
// the first bending frequency in each plane and the first torsion frequency, for n doubling
// from 3 to 96, with their relative errors and observed orders.
//
// The theory, for a chain of uniform segments (a stepped beam):
//  - statics: Timoshenko (bending + shear, and the torsion by e·P of a centroidal force along 1
//    about a shear centre offset by e), integrated exactly segment by segment; and the RFEM
//    division's own exact answer, the chain of springs of the division: each SDE carries the tip
//    force and its moment, its rotation turns the rest of the link, its shear adds (for a tip
//    force this is P L³/(3EJ)(1 − 1/(4n²)) + a P L/(GF) on a uniform segment);
//  - frequencies: the exact frequency equations of Timoshenko bending (shear flexibility and
//    rotary inertia ρJ) and of Saint-Venant torsion (rotary inertia ρ(J1 + J2)), by transfer
//    matrices across the segments. Where a segment's shear centre is offset (e ≠ 0), the SDEs
//    sit off the mass centres: bending along 1 couples with twist and bending along 2 with
//    stretching (2e-5 of the first frequency on the paper's link), so the frequencies have no
//    uncoupled theory here and are reported as not available.
#pragma once

#include <string>
#include <vector>

#include "rfem/scene.hpp"

namespace rfem::studies {

/// One quantity compared against theory.
struct VerifyQuantity {
    std::string key;        ///< Column name, e.g. "tip_force_1".
    std::string label;      ///< For the chart and the table, ASCII.
    std::string unit;       ///< "m/N", "rad/s", ...
    bool available = true;  ///< The theory applies to this link.
    std::string why;        ///< If not available: why.
    double theory = 0.0;    ///< Continuous beam theory.
    std::vector<double> value;          ///< RFEM, one per n.
    std::vector<double> error;          ///< |value − theory| / |theory|, one per n.
    std::vector<double> order;          ///< log2(error(n_k−1) / error(n_k)), k ≥ 1 (NaN for k = 0).
    bool hasDivisionFormula = false;    ///< Statics: the RFEM division's exact answer is known.
    std::vector<double> division;       ///< That answer, one per n.
    std::vector<double> divisionError;  ///< |value − division| / |division|.
};

struct VerifyResult {
    std::vector<int> ns;
    std::vector<VerifyQuantity> quantities;
    std::vector<std::string> notes;  ///< About the link and the theory used.
};

/// The divisions verify uses: 3, 6, 12, 24, 48, 96.
std::vector<int> verifyDivisions();

/// Runs the study for the link of `scene` (its segments; its n, variant, base, gravity and loads
/// are not used). Throws std::invalid_argument if a static solve or an eigen-decomposition fails.
VerifyResult runVerify(const Scene& scene, const std::vector<int>& ns = verifyDivisions());

/// The results as CSV: one row per n and quantity (n, quantity, unit, rfem, theory,
/// relative_error, observed_order, division_formula, error_vs_division_formula).
std::string verifyCsv(const VerifyResult& result);

/// The results as a printed table (a line per n and quantity), with the notes.
std::string verifyTable(const VerifyResult& result);

}  // namespace rfem::studies
