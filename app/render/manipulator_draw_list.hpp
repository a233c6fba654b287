// The manipulator at one instant as a DrawList: pure geometry from the Model, no GL.
//   rigid links 1..J   boxes between successive joint-frame origins (and the last to {r})
//   joints             small boxes on each joint frame, long side along its axis z
//   flexible link      RFEs 0..n as boxes posed by Model::elementPose with q magnified
//   SDEs               small cubes at the spring points, riding on RFE i
//   frames {0}, {r}    RGB axes (x red, y green, z blue); a ground grid in the plane z = 0
#pragma once

#include <cstddef>
#include <vector>

#include "render/draw_list.hpp"
#include "rfem/model.hpp"

namespace rfem::render {

struct ManipulatorStyle {
    /// Scale of the deformation q in the picture: 1 is true scale. The default makes the
    /// paper's millimetre-to-decimetre deflections of an 8 m link visible.
    double magnify = 10.0;
    /// The link is drawn with the rectangle of the same area and second moments as each
    /// segment's section (side √(12 J/F)), enlarged by this factor: true size is a few
    /// pixels against the 8 m length.
    double sectionScale = 3.0;
    /// The drawn section's half sides are at least this share of the link's length, so that a
    /// long slender link stays visible.
    double minSectionFraction = 0.004;
    /// The enlargement by sectionScale stops at this share of the length (never below true size).
    double maxSectionFraction = 0.015;
    // The next three sizes are for a reach of 12 m, scaled with the arm's reach (the sum of its
    // offsets and L).
    double rigidLinkHalfWidth = 0.08;  ///< Half side of the rigid links' square section [m].
    double jointHalfSize = 0.14;       ///< Joint boxes: this across, 1.6× along the axis [m].
    double frameAxisLength = 1.0;      ///< Length of the {0} and {r} axes [m].
    double gridStep = 1.0;             ///< Ground grid spacing [m]; 0: no grid.
    bool showSprings = true;  ///< SDE markers, drawn only while they stand apart (springsDistinguishable).
    Eigen::Vector4f rigidLinkColor = {0.55f, 0.60f, 0.68f, 1.0f};
    Eigen::Vector4f jointColor = {0.30f, 0.32f, 0.36f, 1.0f};
    Eigen::Vector4f elementColor = {0.95f, 0.70f, 0.20f, 1.0f};     ///< Even RFEs.
    Eigen::Vector4f elementAltColor = {0.85f, 0.55f, 0.12f, 1.0f};  ///< Odd RFEs, to see the division.
    Eigen::Vector4f springColor = {0.85f, 0.22f, 0.22f, 1.0f};
    Eigen::Vector4f gridColor = {0.28f, 0.30f, 0.33f, 1.0f};
    /// Colour the RFEs by a field given at SDEs 1..n (link_fields.hpp), on the colour map over
    /// [fieldLo, fieldHi]; null: the plain colours.
    const std::vector<double>* fieldAtSdes = nullptr;
    double fieldLo = 0.0, fieldHi = 1.0;
    bool ghost = true;  ///< The undeformed link as faint edges (when q deforms it).
    Eigen::Vector4f ghostColor = {0.42f, 0.45f, 0.50f, 1.0f};
    Eigen::Vector4f tickColor = {0.95f, 0.95f, 0.95f, 1.0f};  ///< Ticks across the link at RFE joins (every ⌈n/20⌉-th), once SDE markers would merge.
    /// The drawn tip's recent positions in {0} (drawnTip), oldest first: a trail fading out.
    const std::vector<Eigen::Vector3d>* tipTrail = nullptr;
    Eigen::Vector4f trailColor = {0.35f, 0.85f, 1.0f, 1.0f};
};

/// The draw list and where its parts are, so callers and tests can find them.
struct ManipulatorDrawing {
    DrawList list;
    std::size_t firstElementBox = 0;  ///< list.boxes[firstElementBox + i] is RFE i, i = 0..n.
    std::size_t elementCount = 0;     ///< n + 1.
    std::size_t firstSpringBox = 0;   ///< list.boxes[firstSpringBox + i − 1] marks SDE i.
    std::size_t springCount = 0;      ///< n if shown, else 0.
    /// The SDE markers are smaller than a fifth of the RFEs' length L/n: drawn (if shown), since
    /// beyond that they merge into a solid bar.
    bool springsDistinguishable = false;
    Eigen::Matrix4d baseFrame = Eigen::Matrix4d::Identity();  ///< {r} in {0} at the drawn instant.
    Eigen::Vector3d tip = Eigen::Vector3d::Zero();  ///< The drawn (magnified) tip, x3 = L on RFE n [m].
};

/// The manipulator of `model` at time t [s] with link coordinates q (6n values [q_1, …, q_n],
/// not the interleaved state — see coordinatesOfState; nullptr: the undeformed link),
/// deformation scaled by style.magnify.
ManipulatorDrawing buildManipulatorDrawing(const Model& model, double t, const double* q,
                                           const ManipulatorStyle& style = {});

/// Where the tip (x3 = L on RFE n) is drawn at time t for coordinates q magnified by `magnify`,
/// in {0} [m]; q null: undeformed.
Eigen::Vector3d drawnTip(const Model& model, double t, const double* q, double magnify);

/// The coordinates q (6n) out of a state y (12n, interleaved [q_1, q̇_1, q_2, q̇_2, …] as
/// Sample::y and Model hold it): what buildManipulatorDrawing takes.
std::vector<double> coordinatesOfState(const Model& model, const std::vector<double>& y);

/// Half extents (across axis 1, across axis 2) of the drawn section of `segment`, before
/// ManipulatorStyle::sectionScale: √3 times the radii of gyration √(J2/F) and √(J1/F).
Eigen::Vector2d sectionHalfExtents(const Segment& segment);

/// A box of square half side `halfWidth` from point a to point b [m] (zero length: none).
bool boxBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double halfWidth, Box& out);

}  // namespace rfem::render
