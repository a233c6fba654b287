// Rotation-vector kinematics. Near φ = 0 the closed forms cancel digits, so below |φ| = 0.05
// their Taylor series are used (truncation below 1e-16 there).
#include "rotation_vector.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace rfem {
namespace {

constexpr double kSeriesBelow = 0.05;

// The coefficients of the maps as functions of θ = |φ|: R − I = sinc S + a S², J = I − a S + b S²,
// J⁻¹ = I + S/2 + c S², with da/dθ / θ and db/dθ / θ for J̇. One sincos of θ/2 gives them all:
// sin θ = 2 sin(θ/2) cos(θ/2) and 1 − cos θ = 2 sin²(θ/2), which also keeps 1 − cos θ's digits.
struct MapCoefficients {
    double sinc, a, b, c, aPrimeOverTheta, bPrimeOverTheta;
};

// J⁻¹'s c = 1/θ² − cot(θ/2)/(2θ) alone (an SDE's E⁻¹ needs no more), sh, ch = sin, cos θ/2
double inverseSeries(double t2) { return 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0 + t2 * t2 * t2 / 1209600.0; }
double inverseClosed(double theta, double t2, double sh, double ch) { return 1.0 / t2 - ch / (2.0 * theta * sh); }

MapCoefficients mapCoefficients(double theta) {
    const double t2 = theta * theta;
    if (theta < kSeriesBelow)
        return {1.0 - t2 / 6.0 + t2 * t2 / 120.0 - t2 * t2 * t2 / 5040.0,
                0.5 - t2 / 24.0 + t2 * t2 / 720.0 - t2 * t2 * t2 / 40320.0,
                1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0 - t2 * t2 * t2 / 362880.0,
                inverseSeries(t2),
                -1.0 / 12.0 + t2 / 180.0 - t2 * t2 / 6720.0 + t2 * t2 * t2 / 453600.0,
                -1.0 / 60.0 + t2 / 1260.0 - t2 * t2 / 60480.0 + t2 * t2 * t2 / 4989600.0};
    const double sh = std::sin(0.5 * theta), ch = std::cos(0.5 * theta);
    const double s = 2.0 * sh * ch, oneMinusCos = 2.0 * sh * sh, t4 = t2 * t2;
    return {s / theta,
            oneMinusCos / t2,
            (theta - s) / (t2 * theta),
            inverseClosed(theta, t2, sh, ch),
            (theta * s - 2.0 * oneMinusCos) / t4,
            oneMinusCos / t4 - 3.0 * (theta - s) / (t4 * theta)};
}

// S² = φφᵀ − |φ|² I for S = [φ]×, without a matrix product
Eigen::Matrix3d crossSquare(const Eigen::Vector3d& phi, double t2) {
    Eigen::Matrix3d S2 = phi * phi.transpose();
    S2.diagonal().array() -= t2;
    return S2;
}

// x I + y S + z S², entry by entry
Eigen::Matrix3d combination(double x, double y, const Eigen::Matrix3d& S, double z, const Eigen::Matrix3d& S2) {
    Eigen::Matrix3d M = y * S + z * S2;
    M.diagonal().array() += x;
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
    const double t2 = phi.squaredNorm();
    const MapCoefficients k = mapCoefficients(std::sqrt(t2));
    return combination(0.0, k.sinc, crossMatrix(phi), k.a, crossSquare(phi, t2));
}

Eigen::Vector3d vectorOfRotation(const Eigen::Matrix3d& R) {
    const Eigen::AngleAxisd aa(R);
    return aa.angle() * aa.axis();
}

Eigen::Vector3d vectorOfTurn(const Eigen::Matrix3d& T) {
    // skew part sin|φ| φ/|φ|, cos|φ| = 1 + tr T / 2
    const Eigen::Vector3d s = 0.5 * Eigen::Vector3d(T(2, 1) - T(1, 2), T(0, 2) - T(2, 0), T(1, 0) - T(0, 1));
    const double sine = s.norm(), cosine = 1.0 + 0.5 * T.trace();
    // near a half turn the skew part loses the axis: take it from the symmetric part
    if (cosine < -0.5) return vectorOfRotation(Eigen::Matrix3d::Identity() + T);
    // a small rotation (sin|φ| < 0.05, cos|φ| > 0, as an SDE's): |φ|/sin|φ| = asin(x)/x by its
    // series in x = sin|φ| (truncation below 1e-17), without the atan2
    if (sine < kSeriesBelow && cosine > 0.0) {
        const double x2 = sine * sine;
        return (1.0 + x2 * (1.0 / 6.0 + x2 * (3.0 / 40.0 + x2 * (5.0 / 112.0 + x2 * (35.0 / 1152.0 + x2 * (63.0 / 2816.0)))))) * s;
    }
    const double angle = std::atan2(sine, cosine), a2 = angle * angle;
    const double angleOverSine =
        angle < kSeriesBelow ? 1.0 + a2 / 6.0 + 7.0 * a2 * a2 / 360.0 + 31.0 * a2 * a2 * a2 / 15120.0 : angle / sine;
    return angleOverSine * s;
}

Eigen::Matrix3d rightJacobian(const Eigen::Vector3d& phi) {
    const double t2 = phi.squaredNorm();
    const MapCoefficients k = mapCoefficients(std::sqrt(t2));
    return combination(1.0, -k.a, crossMatrix(phi), k.b, crossSquare(phi, t2));
}

Eigen::Matrix3d rightJacobianInverse(const Eigen::Vector3d& phi) {
    // c = 1/θ² − cot(θ/2)/(2θ), finite through θ = π, singular at 2π
    const double t2 = phi.squaredNorm(), theta = std::sqrt(t2);
    const double c = theta < kSeriesBelow ? inverseSeries(theta * theta)  // θ², as mapCoefficients has it
                                          : inverseClosed(theta, theta * theta, std::sin(0.5 * theta), std::cos(0.5 * theta));
    return combination(1.0, 0.5, crossMatrix(phi), c, crossSquare(phi, t2));
}

RightJacobianInverseAction::RightJacobianInverseAction(const Eigen::Vector3d& phi) : phi_(phi), t2_(phi.squaredNorm()) {
    const double theta = std::sqrt(t2_);
    c_ = theta < kSeriesBelow ? inverseSeries(theta * theta)
                              : inverseClosed(theta, theta * theta, std::sin(0.5 * theta), std::cos(0.5 * theta));
}

Eigen::Vector3d RightJacobianInverseAction::times(const Eigen::Vector3d& v) const {
    return v + 0.5 * phi_.cross(v) + c_ * (phi_.dot(v) * phi_ - t2_ * v);
}

Eigen::Vector3d RightJacobianInverseAction::transposeTimes(const Eigen::Vector3d& v) const {
    return v - 0.5 * phi_.cross(v) + c_ * (phi_.dot(v) * phi_ - t2_ * v);
}

Eigen::Vector3d rightJacobianRate(const Eigen::Vector3d& phi, const Eigen::Vector3d& phidot) {
    // J̇ = −(a'θ̇) S − a Ṡ + (b'θ̇) S² + b (Ṡ S + S Ṡ) with θ̇ = φ·φ̇/θ; applied to φ̇ the Ṡ φ̇ terms vanish
    const MapCoefficients k = mapCoefficients(phi.norm());
    const double p = phi.dot(phidot);
    const Eigen::Vector3d c = phi.cross(phidot);
    return -k.aPrimeOverTheta * p * c + k.bPrimeOverTheta * p * phi.cross(c) + k.b * phidot.cross(c);
}

RotationVectorMaps rotationVectorMaps(const Eigen::Vector3d& phi) {
    // the expressions of turnOfVector, rightJacobian and rightJacobianInverse, term for term (so
    // the values are theirs bit for bit), with the coefficients and S² formed once
    const double t2 = phi.squaredNorm();
    const MapCoefficients k = mapCoefficients(std::sqrt(t2));
    const Eigen::Matrix3d S = crossMatrix(phi), S2 = crossSquare(phi, t2);
    RotationVectorMaps m;
    m.turn = combination(0.0, k.sinc, S, k.a, S2);
    m.J = combination(1.0, -k.a, S, k.b, S2);
    m.Jinv = combination(1.0, 0.5, S, k.c, S2);
    m.a = k.a, m.b = k.b, m.aPrimeOverTheta = k.aPrimeOverTheta, m.bPrimeOverTheta = k.bPrimeOverTheta;
    return m;
}

Eigen::Vector3d rightJacobianRate(const RotationVectorMaps& maps, const Eigen::Vector3d& phi, const Eigen::Vector3d& phidot) {
    const double p = phi.dot(phidot);
    const Eigen::Vector3d c = phi.cross(phidot);
    return -maps.aPrimeOverTheta * p * c + maps.bPrimeOverTheta * p * phi.cross(c) + maps.b * phidot.cross(c);
}

RotationVectorTurn rotationVectorTurn(const Eigen::Vector3d& phi) {
    const double t2 = phi.squaredNorm();
    const MapCoefficients k = mapCoefficients(std::sqrt(t2));
    RotationVectorTurn m;
    m.turn = combination(0.0, k.sinc, crossMatrix(phi), k.a, crossSquare(phi, t2));
    m.phi = phi;
    m.a = k.a, m.b = k.b, m.c = k.c, m.aPrimeOverTheta = k.aPrimeOverTheta, m.bPrimeOverTheta = k.bPrimeOverTheta;
    return m;
}

Eigen::Vector3d rightJacobianRate(const RotationVectorTurn& turn, const Eigen::Vector3d& phidot) {
    const Eigen::Vector3d& phi = turn.phi;
    const double p = phi.dot(phidot);
    const Eigen::Vector3d c = phi.cross(phidot);
    return -turn.aPrimeOverTheta * p * c + turn.bPrimeOverTheta * p * phi.cross(c) + turn.b * phidot.cross(c);
}

TurnAndRate turnAndRate(const Eigen::Vector3d& phi, const Eigen::Vector3d& phidot) {
    // sinc, a and b of mapCoefficients only
    const double t2 = phi.squaredNorm(), theta = std::sqrt(t2);
    double sinc = 1.0 - t2 / 6.0 + t2 * t2 / 120.0 - t2 * t2 * t2 / 5040.0;
    double a = 0.5 - t2 / 24.0 + t2 * t2 / 720.0 - t2 * t2 * t2 / 40320.0;
    double b = 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0 - t2 * t2 * t2 / 362880.0;
    if (theta >= kSeriesBelow) {
        const double sh = std::sin(0.5 * theta), ch = std::cos(0.5 * theta), s = 2.0 * sh * ch;
        sinc = s / theta;
        a = 2.0 * sh * sh / t2;
        b = (theta - s) / (t2 * theta);
    }
    const Eigen::Vector3d c = phi.cross(phidot);
    return {combination(0.0, sinc, crossMatrix(phi), a, crossSquare(phi, t2)), phidot - a * c + b * phi.cross(c)};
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
