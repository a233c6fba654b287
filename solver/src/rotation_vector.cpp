// Rotation-vector kinematics. Near φ = 0 the closed forms cancel digits, so below |φ| = 0.05
// their Taylor series are used (truncation below 1e-16 there).
#include "rotation_vector.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace rfem {
namespace {

constexpr double kSeriesBelow = 0.05, kSeriesBelow2 = kSmallRotation2;  // on |φ|, on |φ|² (rotation_vector.hpp)

// The coefficients of the maps as functions of θ = |φ|: R − I = sinc S + a S², J = I − a S + b S²,
// J⁻¹ = I + S/2 + c S², with da/dθ / θ and db/dθ / θ for J̇. One sincos of θ/2 gives them all:
// sin θ = 2 sin(θ/2) cos(θ/2) and 1 − cos θ = 2 sin²(θ/2), which also keeps 1 − cos θ's digits.
struct MapCoefficients {
    double sinc, a, b, c, aPrimeOverTheta, bPrimeOverTheta;
};

// c0 + c1 x + c2 x² + c3 x³ by Horner's rule (the series' coefficients folded at compile time:
// no division at run time)
constexpr double series(double x, double c0, double c1, double c2, double c3) { return c0 + x * (c1 + x * (c2 + x * c3)); }

// J⁻¹'s c = 1/θ² − cot(θ/2)/(2θ) alone (an SDE's E⁻¹ needs no more), sh, ch = sin, cos θ/2; one
// division, r = 1/(θ sh), gives 1/θ = sh r
double inverseSeries(double t2) { return inverseCoefficientSeries(t2); }
double inverseClosed(double theta, double sh, double ch) {
    const double r = 1.0 / (theta * sh), inv = sh * r;
    return inv * inv - 0.5 * ch * r;
}

// of t2 = |φ|²: the square root is taken for the closed forms alone
// always inlined: returned through memory, its six scalars were read back as packets by the
// callers (rotationVectorTurn: a stalled load per rotation vector)
[[gnu::always_inline]] inline MapCoefficients mapCoefficients(double t2) {
    if (t2 < kSeriesBelow2)
        return {series(t2, 1.0, -1.0 / 6.0, 1.0 / 120.0, -1.0 / 5040.0),
                series(t2, 0.5, -1.0 / 24.0, 1.0 / 720.0, -1.0 / 40320.0),
                series(t2, 1.0 / 6.0, -1.0 / 120.0, 1.0 / 5040.0, -1.0 / 362880.0),
                inverseSeries(t2),
                series(t2, -1.0 / 12.0, 1.0 / 180.0, -1.0 / 6720.0, 1.0 / 453600.0),
                series(t2, -1.0 / 60.0, 1.0 / 1260.0, -1.0 / 60480.0, 1.0 / 4989600.0)};
    const double theta = std::sqrt(t2), sh = std::sin(0.5 * theta), ch = std::cos(0.5 * theta);
    // one division: r = 1/(θ sh) gives 1/θ = sh r and cot(θ/2)/θ = ch r
    const double r = 1.0 / (theta * sh), inv = sh * r, inv2 = inv * inv, inv4 = inv2 * inv2;
    const double s = 2.0 * sh * ch, oneMinusCos = 2.0 * sh * sh;
    return {s * inv,
            oneMinusCos * inv2,
            (theta - s) * inv2 * inv,
            inv2 - 0.5 * ch * r,
            (theta * s - 2.0 * oneMinusCos) * inv4,
            oneMinusCos * inv4 - 3.0 * (theta - s) * inv4 * inv};
}

// x I + y S + z S² for S = [φ]×, S² = φφᵀ − |φ|² I, entry by entry from φ (t2 = |φ|²): each of
// y φ_k and z φ_i φ_j formed once for the two entries that share it (the values those of
// y S + z S² + x I taken matrix by matrix, bit for bit)
Eigen::Matrix3d combination(double x, double y, const Eigen::Vector3d& phi, double z, double t2) {
    const double y0 = y * phi[0], y1 = y * phi[1], y2 = y * phi[2];
    const double z01 = z * (phi[0] * phi[1]), z02 = z * (phi[0] * phi[2]), z12 = z * (phi[1] * phi[2]);
    Eigen::Matrix3d M;
    M << z * (phi[0] * phi[0] - t2) + x, -y2 + z01, y1 + z02,  //
        y2 + z01, z * (phi[1] * phi[1] - t2) + x, -y0 + z12,  //
        -y1 + z02, y0 + z12, z * (phi[2] * phi[2] - t2) + x;
    return M;
}

}  // namespace

Eigen::Matrix3d crossMatrix(const Eigen::Vector3d& w) {
    Eigen::Matrix3d S;
    S << 0.0, -w[2], w[1], w[2], 0.0, -w[0], -w[1], w[0], 0.0;
    return S;
}

Eigen::Matrix3d rotationOfVector(const Eigen::Vector3d& phi) { return Eigen::Matrix3d::Identity() + turnOfVector(phi); }

Eigen::Matrix3d turnOfVector(const Eigen::Vector3d& phi) {
    // sinc and a alone, by mapCoefficients' expressions (the same values)
    const double t2 = phi.squaredNorm();
    if (t2 < kSeriesBelow2)
        return combination(0.0, series(t2, 1.0, -1.0 / 6.0, 1.0 / 120.0, -1.0 / 5040.0), phi,
                           series(t2, 0.5, -1.0 / 24.0, 1.0 / 720.0, -1.0 / 40320.0), t2);
    const double theta = std::sqrt(t2), sh = std::sin(0.5 * theta), ch = std::cos(0.5 * theta);
    const double r = 1.0 / (theta * sh), inv = sh * r, inv2 = inv * inv;
    return combination(0.0, 2.0 * sh * ch * inv, phi, 2.0 * sh * sh * inv2, t2);
}

Eigen::Vector3d vectorOfRotation(const Eigen::Matrix3d& R) {
    const Eigen::AngleAxisd aa(R);
    return aa.angle() * aa.axis();
}

Eigen::Vector3d vectorOfLargerTurn(const Eigen::Matrix3d& T, const Eigen::Vector3d& s, double sine2, double cosine) {
    // near a half turn the skew part loses the axis: take it from the symmetric part
    if (cosine < -0.5) return vectorOfRotation(Eigen::Matrix3d::Identity() + T);
    const double sine = std::sqrt(sine2), angle = std::atan2(sine, cosine), a2 = angle * angle;
    const double angleOverSine =
        angle < kSeriesBelow ? 1.0 + a2 / 6.0 + 7.0 * a2 * a2 / 360.0 + 31.0 * a2 * a2 * a2 / 15120.0 : angle / sine;
    return angleOverSine * s;
}

Eigen::Matrix3d rightJacobian(const Eigen::Vector3d& phi) {
    const double t2 = phi.squaredNorm();
    const MapCoefficients k = mapCoefficients(t2);
    return combination(1.0, -k.a, phi, k.b, t2);
}

Eigen::Matrix3d rightJacobianInverse(const Eigen::Vector3d& phi) {
    // c = 1/θ² − cot(θ/2)/(2θ), finite through θ = π, singular at 2π
    const double t2 = phi.squaredNorm();
    double c = inverseSeries(t2);  // as mapCoefficients has it
    if (t2 >= kSeriesBelow2) {
        const double theta = std::sqrt(t2);
        c = inverseClosed(theta, std::sin(0.5 * theta), std::cos(0.5 * theta));
    }
    return combination(1.0, 0.5, phi, c, t2);
}

double RightJacobianInverseAction::inverseCoefficientClosed(double t2) {
    const double theta = std::sqrt(t2);
    return inverseClosed(theta, std::sin(0.5 * theta), std::cos(0.5 * theta));
}

Eigen::Vector3d rightJacobianRate(const Eigen::Vector3d& phi, const Eigen::Vector3d& phidot) {
    // J̇ = −(a'θ̇) S − a Ṡ + (b'θ̇) S² + b (Ṡ S + S Ṡ) with θ̇ = φ·φ̇/θ; applied to φ̇ the Ṡ φ̇ terms vanish
    const MapCoefficients k = mapCoefficients(phi.squaredNorm());
    const double p = phi.dot(phidot);
    const Eigen::Vector3d c = phi.cross(phidot);
    return -k.aPrimeOverTheta * p * c + k.bPrimeOverTheta * p * phi.cross(c) + k.b * phidot.cross(c);
}

RotationVectorMaps rotationVectorMaps(const Eigen::Vector3d& phi) {
    // the expressions of turnOfVector, rightJacobian and rightJacobianInverse, term for term (so
    // the values are theirs bit for bit), with the coefficients formed once
    const double t2 = phi.squaredNorm();
    const MapCoefficients k = mapCoefficients(t2);
    RotationVectorMaps m;
    m.turn = combination(0.0, k.sinc, phi, k.a, t2);
    m.J = combination(1.0, -k.a, phi, k.b, t2);
    m.Jinv = combination(1.0, 0.5, phi, k.c, t2);
    m.a = k.a, m.b = k.b, m.aPrimeOverTheta = k.aPrimeOverTheta, m.bPrimeOverTheta = k.bPrimeOverTheta;
    return m;
}

Eigen::Vector3d rightJacobianRate(const RotationVectorMaps& maps, const Eigen::Vector3d& phi, const Eigen::Vector3d& phidot) {
    const double p = phi.dot(phidot);
    const Eigen::Vector3d c = phi.cross(phidot);
    return -maps.aPrimeOverTheta * p * c + maps.bPrimeOverTheta * p * phi.cross(c) + maps.b * phidot.cross(c);
}

RotationVectorTurn rotationVectorTurn(const Eigen::Vector3d& phi) {
    RotationVectorTurn m;
    rotationVectorTurn(phi, m);
    return m;
}

void rotationVectorTurn(const Eigen::Vector3d& phi, RotationVectorTurn& m) {
    const double t2 = phi.squaredNorm();
    const MapCoefficients k = mapCoefficients(t2);
    m.turn = combination(0.0, k.sinc, phi, k.a, t2);
    m.phi = phi;
    m.a = k.a, m.b = k.b, m.c = k.c, m.aPrimeOverTheta = k.aPrimeOverTheta, m.bPrimeOverTheta = k.bPrimeOverTheta;
}

Eigen::Vector3d eulerXyzAngles(const Eigen::Matrix3d& R) {
    // R = Rx(θ1)Ry(θ2)Rz(θ3): R02 = sin θ2, R12 = −sin θ1 cos θ2, R22 = cos θ1 cos θ2,
    // R01 = −cos θ2 sin θ3, R00 = cos θ2 cos θ3
    return {std::atan2(-R(1, 2), R(2, 2)), std::atan2(R(0, 2), std::hypot(R(1, 2), R(2, 2))),
            std::atan2(-R(0, 1), R(0, 0))};
}

Eigen::Matrix3d eulerXyzRateMatrix(const Eigen::Vector3d& theta) {
    // ω = E θ̇ with E = [Rz(θ3)ᵀRy(θ2)ᵀe1, Rz(θ3)ᵀe2, e3] = [[cb cc, sc, 0], [−cb sc, cc, 0], [sb, 0, 1]]
    const double sb = std::sin(theta[1]), cb = std::cos(theta[1]);
    const double sc = std::sin(theta[2]), cc = std::cos(theta[2]);
    Eigen::Matrix3d Einv;
    Einv << cc / cb, -sc / cb, 0.0, sc, cc, 0.0, -sb * cc / cb, sb * sc / cb, 1.0;
    return Einv;
}

}  // namespace rfem
