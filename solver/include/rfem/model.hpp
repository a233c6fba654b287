// The equations of motion (38) of docs/model.md §4 for a flexible link on a moving base:
//   M q̈ + (B(t) + L) q̇ + (C(t) + K) q + F(t) + Ω(q) = Q.
// A Model is compiled once from a ModelDefinition and never changes; all state (t, q, q̇) is
// passed in. Every member function is const and thread-safe.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rfem/base_motion.hpp"
#include "rfem/link.hpp"

namespace rfem {

/// The paper's special cases of (38) (docs/model.md §4).
enum class Variant {
    StaticLinear,     ///< B = C = 0, F = 0, Ω = 0: vibrations about static equilibrium.
    StaticNonlinear,  ///< B = C = 0, F = 0, with Ω: the axial-force coupling (docs/model.md §4), no shortening.
    Linear,           ///< Moving base, Ω = 0.
    Nonlinear,        ///< All terms (the paper's results).
    Rigid,            ///< n = 0: the link moves rigidly with the base.
    Exact,            ///< Beyond the paper: finite rotations of the RFEs, exact kinetic energy
                      ///< and the exact gradient of the SDE energy (see "The exact variant").
};
/// One row of the variant registry.
struct VariantInfo {
    Variant variant;
    const char* name;     ///< Scene spelling, e.g. "nonlinear".
    const char* summary;  ///< One line for help texts and lists.
    bool movingBase;      ///< B, C and F of the base motion are kept.
    bool smallAngle;      ///< The paper's linearised rotations (all but exact).
};
/// Every variant, in the order the tools list them.
const std::vector<VariantInfo>& variantRegistry();
/// Scene spelling of a variant ("static-linear", ..., "rigid").
std::string variantName(Variant v);
/// Parses a scene spelling; returns false if unknown.
bool parseVariant(const std::string& name, Variant& out);
/// The spellings of every variant, in registry order.
std::vector<std::string> variantNames();

/// The rotational deformation of an SDE of the exact variant (exact_sde.hpp).
enum class SdeRotation {
    RotationVector,  ///< θ = log(R_lᵀR_p): symmetric in l and p, second order in n (the default).
    EulerXyz,        ///< θ = the body-fixed X-Y-Z Euler angles of R_lᵀR_p (Simbody's bushing):
                     ///< not symmetric, first order in n where bending and twist couple.
};
/// Scene spelling of a measure ("rotation-vector", "euler-xyz").
std::string sdeRotationName(SdeRotation r);
/// Parses a scene spelling; returns false if unknown.
bool parseSdeRotation(const std::string& name, SdeRotation& out);
/// The spellings of every measure, the default first.
std::vector<std::string> sdeRotationNames();

/// The coordinates integrated (`model.coordinates`).
enum class Coordinates {
    Full,    ///< All six per RFE (the default).
    Planar,  ///< The three in-plane ones per RFE, where the link provably stays in one plane
             ///< (planarMotion() in validation.hpp checks it; the out-of-plane ones are zero).
};
/// Scene spelling ("full", "planar").
std::string coordinatesName(Coordinates c);
/// Parses a scene spelling; returns false if unknown.
bool parseCoordinates(const std::string& name, Coordinates& out);
/// The spellings, the default first.
std::vector<std::string> coordinatesNames();

/// Rayleigh damping αM + βK, added to the SDE dampers of the segments (docs/model.md §4).
struct RayleighDamping {
    double alpha = 0.0;  ///< Mass-proportional coefficient α [1/s]. Typical: 0.
    double beta = 0.0;   ///< Stiffness-proportional coefficient β [s]. Typical: 1e-4.
};

/// A point load on the link, at the point (0, 0, x3) of the undeformed link.
struct PointLoad {
    double x3 = 0.0;                               ///< Position along axis 3 of {r} [m].
    Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< Force in {r} axes [N].
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();  ///< Moment in {r} axes [N m].
};

/// Everything that defines a model; compiled into a Model.
struct ModelDefinition {
    std::vector<Segment> segments;                        ///< Along axis 3 from the clamp.
    int n = 6;                                            ///< Number of moving RFEs (0: rigid); required in a
                                                          ///< scene file (6: the example's).
    Variant variant = Variant::Nonlinear;
    SdeRotation sdeRotation = SdeRotation::RotationVector;  ///< Exact variant only.
    Coordinates coordinates = Coordinates::Full;          ///< Planar: 3 per RFE are integrated.
    BaseChain base;                                       ///< Prescribed motion of {r}.
    Eigen::Vector3d gravity = Eigen::Vector3d::Zero();    ///< g in {0} [m/s²]. Example: (0,0,−9.81).
    std::vector<PointLoad> loads;
    RayleighDamping rayleigh;
};

/// Diagonal of M_i, (20): [m, m, m, h2 + h3, h1 + h3, h1 + h2] [kg, kg m²].
Eigen::Matrix<double, 6, 1> massDiagonal(const RigidElement& element);

/// Kinetic terms of one RFE (closed forms (20)–(22)).
struct KineticBlock {
    Eigen::Matrix<double, 6, 1> M;  ///< Diagonal of M_i [kg, kg m²].
    Eigen::Matrix<double, 6, 6> B;  ///< B_i(t), velocity-proportional (Coriolis) [kg/s, ...].
    Eigen::Matrix<double, 6, 6> C;  ///< C_i(t), displacement-proportional (centrifugal) [N/m, ...].
    Eigen::Matrix<double, 6, 1> F;  ///< F_i(t), inertial forces of the base motion [N, N m].
};

/// Closed forms (20)–(22) for RFE `element` whose undeformed frame {i'} has pose A_i0 in {0},
/// with V = Ȧ_i0ᵀ A_i0 and W = Ä_i0ᵀ A_i0.
KineticBlock kineticBlock(const RigidElement& element, const Eigen::Matrix4d& V,
                          const Eigen::Matrix4d& W);

/// Deformation of one SDE from the linearised positions (34): Δx = x^e_p − x^e_l [m] and
/// Δφ = φ_p − φ_l [rad], in {r} axes. qL is null for RFE 0 (clamped).
struct SdeDeformation {
    Eigen::Vector3d dx;
    Eigen::Vector3d dphi;
};
SdeDeformation sdeDeformation(const SpringDampingElement& sde, const double* qL, const double* qP);

/// Generalised elastic forces ∂V_e/∂q of one SDE on its two RFEs, (32)–(35).
struct SdeForce {
    Eigen::Matrix<double, 6, 1> onL;  ///< On RFE l [N, N m].
    Eigen::Matrix<double, 6, 1> onP;  ///< On RFE p [N, N m].
};
/// Force of SDE `sde` for coordinates q_l, q_p. `withOmega` adds the quadratic part Ω.
/// `c` and `k` are the stiffnesses to use (the SDE's springs, or its dampers with rates).
SdeForce sdeForce(const SpringDampingElement& sde, const std::array<double, 3>& c,
                  const std::array<double, 3>& k, const double* qL, const double* qP,
                  bool withOmega);
/// ∂(sdeForce)/∂[q_l, q_p], 12×12 (rows: onL then onP).
Eigen::Matrix<double, 12, 12> sdeTangent(const SpringDampingElement& sde,
                                         const std::array<double, 3>& c,
                                         const std::array<double, 3>& k, const double* qL,
                                         const double* qP, bool withOmega);

/// Tip displacement reported as in the paper's figures (docs/model.md §5).
struct TipDisplacement {
    double U2 = 0.0;     ///< −u1 [m].
    double U3 = 0.0;     ///< −u2 [m].
    double theta = 0.0;  ///< Twist φ_n3 [rad].
    double U = 0.0;      ///< Longitudinal u3 [m].
};

/// Energies of the link [J].
struct Energies {
    double kinetic = 0.0;  ///< Kinetic energy in the inertial frame {0}, all RFEs.
    double elastic = 0.0;  ///< Strain energy of the SDEs (linearised strain measure (34)).
};

/// Jacobian of the state derivative in 12×12 blocks per RFE (block tridiagonal).
struct BlockJacobian {
    std::vector<Eigen::Matrix<double, 12, 12>> lower;  ///< ∂ẏ_i/∂y_{i−1}; lower[0] unused.
    std::vector<Eigen::Matrix<double, 12, 12>> diag;   ///< ∂ẏ_i/∂y_i.
    std::vector<Eigen::Matrix<double, 12, 12>> upper;  ///< ∂ẏ_i/∂y_{i+1}; upper[n−1] unused.
    /// 2 on a planar view (Model::planarView): each 12-block holds two RFEs' in-plane
    /// coordinates, [q_a, q_b, q̇_a, q̇_b] (3 each), tridiagonal in RFEs within the blocks.
    int rfesPerBlock = 1;
};

/// The compiled, immutable model. State y = [q_1, q̇_1, q_2, q̇_2, …] (12 per RFE,
/// interleaved so that the Jacobian is banded: 17 above and 23 below the diagonal).
///
/// The exact variant: q_i = [u, φ], u = x_i − (0, 0, x3c_i) the displacement of the mass centre
/// in {r} axes [m] and φ the rotation vector of the RFE's finite rotation R_i = exp([φ]×)
/// relative to {r} [rad]. Each RFE is a rigid body (Newton–Euler in the moving frame {r}, with
/// ω = J(φ) φ̇, J the right Jacobian of SO(3); singular only at |φ| = 2π, i.e. an element turned
/// a full revolution against its clamp). Each SDE is the 6-DOF spring of exact_sde.hpp. Forces
/// are exact; the Jacobian is by banded difference quotients (37 right-hand sides, O(n)).
/// Gravity acts at the mass centres; a point load's force (in {r} axes) acts at its material
/// point and its moment is fixed in {r} axes. Rayleigh αM damps the velocities relative to {r}.
class Model {
public:
    explicit Model(const ModelDefinition& definition);

    const ModelDefinition& definition() const { return def_; }
    const LinkDivision& division() const { return div_; }
    Variant variant() const { return def_.variant; }
    int rfeCount() const { return div_.n; }         ///< n.
    int dofs() const { return planar_ ? planarDofs_ : 6 * div_.n; }  ///< 6n generalised coordinates.
    int stateSize() const { return 2 * dofs(); }    ///< 12n first-order states.

    /// The reduced model the integrators see for model.coordinates = "planar"
    /// (planar_reduction.cpp): the same link, on the in-plane coordinates only, for a plane
    /// normal to axis `normalAxis` (0 or 1) of {r}. Its state packs two RFEs per 12-block,
    /// [q_a, q_b, q̇_a, q̇_b] with q = the 3 in-plane coordinates (in the order of q_i) of RFEs
    /// a = 2j and b = 2j + 1 (a last, odd RFE is paired with a phantom at rest), so that
    /// stateDerivative and stateJacobian keep the block-tridiagonal layout every method
    /// expects: dofs() = 6 ⌈n/2⌉. Only stateDerivative, stateJacobian, dofs and stateSize have
    /// the reduced meaning; embedPlanar/projectPlanar convert states.
    Model planarView(int normalAxis) const;
    bool isPlanarView() const { return planar_ != nullptr; }
    /// Planar view only: the plane's normal axis of {r} (0 or 1).
    int planarNormal() const;
    /// Planar view only: the full state (12n) of a reduced one, and back (the out-of-plane
    /// coordinates dropped).
    void embedPlanar(const double* reduced, double* full) const;
    void projectPlanar(const double* full, double* reduced) const;
    /// embedPlanar writing the in-plane entries only: `full`'s others must be zero already.
    void scatterPlanar(const double* reduced, double* full) const;
    static constexpr int kUpperBandwidth = 17;
    static constexpr int kLowerBandwidth = 23;

    /// Base pose as the equations see it (static variants: the pose at t with zero derivatives).
    BasePose basePose(double t) const;
    /// Kinetic blocks of every moving RFE at t (static variants: M only).
    std::vector<KineticBlock> kineticBlocks(const BasePose& base) const;

    /// ẏ(t, y): the equations of motion solved for q̈ (M is diagonal). Costs O(n).
    void stateDerivative(double t, const double* y, double* ydot) const;
    /// ∂ẏ/∂y in blocks (analytic, including the tangent of Ω). Costs O(n).
    void stateJacobian(double t, const double* y, BlockJacobian& out) const;

    /// K q + Ω(q) (Ω only in the nonlinear variants): generalised elastic forces, 6n.
    void elasticForces(const double* q, double* out) const;
    /// Linear damping forces L q̇, 6n (exact variant: linearised about the undeformed state).
    void dampingForces(const double* qdot, double* out) const;
    /// External loads Q at t (gravity and point loads), 6n.
    void externalLoads(double t, double* out) const;

    /// Tip displacement for coordinates q (6n).
    TipDisplacement tipDisplacement(const double* q) const;
    /// Kinetic and elastic energy at (t, y).
    Energies energies(double t, const double* y) const;
    /// energies() for a state whose out-of-plane coordinates (for the plane normal to axis
    /// `normalAxis`, 0 or 1, of {r}) are zero, reading only the in-plane ones: the output
    /// samples of a planar run (planar_energies.cpp; the exact variant's in planar_exact.cpp).
    Energies inPlaneEnergies(double t, const double* y, int normalAxis) const;
    /// Exact variant: re-expresses every rotation vector with |φ| > 5π/4 by the equivalent one
    /// of |φ| < 3π/4 (φ(1 − 2π/|φ|): the same rotation, with φ̇ giving the same angular
    /// velocity), so that φ stays far from the singularity at |φ| = 2π; the margin beyond π keeps
    /// an element resting near a half turn from switching back and forth. Returns whether any
    /// changed; other variants never change y.
    bool reparametrize(double* y) const;
    /// Pose in {0} of RFE i (0..n) for coordinates q: the rotation of the rotation vector φ_i
    /// (exact in the exact variant; for the others it agrees with (5) to first order).
    Eigen::Matrix4d elementPose(double t, int i, const double* q) const;

private:
    struct PlanarPacking;  // planar_reduction.cpp
    void planarStateDerivative(double t, const double* y, double* ydot) const;
    void planarSmallAngleDerivative(double t, const double* y, double* ydot) const;
    void planarStateJacobian(double t, const double* y, BlockJacobian& out) const;
    // the exact variant's own in-plane equations (planar_exact.cpp)
    void planarExactDerivative(int normalAxis, double t, const double* y, double* ydot) const;
    void planarExactJacobian(int normalAxis, double t, const double* y, BlockJacobian& out) const;
    Energies planarExactEnergies(double t, const double* y, int normalAxis) const;
    bool hasOmega() const;
    // the exact variant (exact_dynamics.cpp)
    void exactStateDerivative(double t, const double* y, double* ydot) const;
    void exactStateJacobian(double t, const double* y, BlockJacobian& out) const;
    void exactElasticForces(const double* q, double* out) const;
    TipDisplacement exactTipDisplacement(const double* q) const;
    Energies exactEnergies(double t, const double* y) const;
    bool movingBase() const;
    // Σ over SDEs of sdeForce with the coefficients c, k of each SDE, on coordinates x (6n)
    void assembleSdeForces(const double* x, std::array<double, 3> SpringDampingElement::*c,
                           std::array<double, 3> SpringDampingElement::*k, bool withOmega, double* out) const;

    ModelDefinition def_;
    CompiledBaseChain base_;  // def_.base, prepared for evaluation at every right-hand side
    LinkDivision div_;
    std::vector<int> loadElement_;  // RFE index of each point load (0: on the clamp, ignored)
    bool hasDamping_ = false;       // any SDE damper or Rayleigh term: else L q̇ is skipped
    std::shared_ptr<const PlanarPacking> planar_;  // set in a planar view only
    int planarDofs_ = 0;
    // names this model's definition for per-thread memos keyed by it (a copy shares it, as it
    // shares the definition): the exact variant's base motion per time (exact_dynamics.cpp)
    std::uint64_t instance_ = 0;
};

}  // namespace rfem
