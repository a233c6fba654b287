// Edits of a joint profile made by the profile editor, as plain functions on rfem::JointProfile
// (the ImGui part is profile_editor.*). Every function leaves a valid profile behind.
#pragma once

#include <string>
#include <vector>

#include "rfem/base_motion.hpp"

namespace rfem::view {

/// Scene spellings of the kinds, in the order of the editor's combo box.
const std::vector<std::string>& profileKindNames();
int profileKindIndex(JointProfile::Kind kind);
JointProfile::Kind profileKindAt(int index);

/// The profile switched to `kind`, keeping what carries over: the current ψ(0) becomes
/// `initial`; keyframes keep the motion (keyframesOf).
JointProfile convertProfile(const JointProfile& profile, JointProfile::Kind kind, double horizon);

/// How far one profile is from another over [0, horizon], sampled densely.
struct ProfileDistance {
    double value = 0.0;     ///< Largest |Δψ| [rad or m].
    double velocity = 0.0;  ///< Largest |Δψ̇| [rad/s or m/s].
};
ProfileDistance profileDistance(const JointProfile& a, const JointProfile& b, double horizon);

/// Keyframes that keep the motion of `profile` over [0, horizon]: knots at 0, the horizon and
/// the profile's own breakpoints (start, start + duration), with its exact values, velocities
/// and accelerations, intervals halved until the quintic Hermite between them stays within
/// `tolerance` of ψ (and tolerance per second of ψ̇) — a steady spin stays a steady spin.
JointProfile keyframesOf(const JointProfile& profile, double horizon, double tolerance = 1e-6);

/// "keyframes: 9 knots, within 3.1e-08 rad and 2.2e-07 rad/s of the spin-up": what a
/// conversion changed, for the editor to show.
std::string describeConversion(const JointProfile& before, const JointProfile& after, double horizon);

/// Smallest time between two knots a drag may leave [s].
constexpr double kMinKnotSpacing = 1e-3;

/// Moves knot `index` to (t, value): t is clamped to stay kMinKnotSpacing inside its
/// neighbours (and ≥ 0) so the times stay strictly increasing. Returns the time used.
double dragKnot(JointProfile& profile, int index, double t, double value);
/// Inserts a knot at t on the current curve (ψ, and ψ̇/ψ̈ if the profile lists them).
/// Returns its index, or −1 if t is closer than kMinKnotSpacing to an existing knot.
int insertKnot(JointProfile& profile, double t);
/// Removes knot `index`, keeping at least two. Returns false if it was not removed.
bool removeKnot(JointProfile& profile, int index);
/// Index of the knot nearest to (t, value) within the given radii, or −1.
int nearestKnot(const JointProfile& profile, double t, double value, double timeRadius, double valueRadius);

/// ψ, ψ̇, ψ̈ at `count` ≥ 2 evenly spaced times over [t0, t1], for the editor's plots.
struct ProfileCurves {
    std::vector<double> t, value, velocity, acceleration;
};
ProfileCurves sampleProfile(const JointProfile& profile, double t0, double t1, int count);

/// Largest |ψ̇| over [0, horizon] (sampled): the spin rate the model panel checks [rad/s].
double peakRate(const JointProfile& profile, double horizon);

}  // namespace rfem::view
