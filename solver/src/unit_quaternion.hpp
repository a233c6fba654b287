// Unit quaternions of the exact variant's rotation vectors: what the output samples' energies
// need of an element's rotation (R applied to a vector, the relative rotation of two elements
// and its rotation vector) from one sincos of |φ|/2, without forming 3 × 3 matrices.
// For one rotation (double, Eigen::Vector3d) or two at once, side by side in the lanes of SSE
// packets (Eigen::Array2d, Lanes3): the samples' energies take two RFEs at a time, since a
// 3-vector's scalar code spends as many instructions moving values as computing. The same
// operations per lane either way; what branches on the angle is done lane by lane.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <type_traits>

namespace rfem {

/// Two 3-vectors in lanes: column j holds their j-th components (one packet).
using Lanes3 = Eigen::Array<double, 2, 3>;

/// The vector type of scalar T: Eigen::Vector3d of double, Lanes3 of Eigen::Array2d.
template <class T>
using Vec3Of = std::conditional_t<std::is_same_v<T, double>, Eigen::Vector3d, Lanes3>;

/// The few vector operations the helpers use, for either kind.
inline Eigen::Vector3d cross(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.cross(b); }
inline Lanes3 cross(const Lanes3& a, const Lanes3& b) {  // Eigen's cross, lane by lane
    Lanes3 c;
    c.col(0) = a.col(1) * b.col(2) - a.col(2) * b.col(1);
    c.col(1) = a.col(2) * b.col(0) - a.col(0) * b.col(2);
    c.col(2) = a.col(0) * b.col(1) - a.col(1) * b.col(0);
    return c;
}
inline double dot(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.dot(b); }
inline Eigen::Array2d dot(const Lanes3& a, const Lanes3& b) {
    return a.col(0) * b.col(0) + a.col(1) * b.col(1) + a.col(2) * b.col(2);
}
inline Eigen::Vector3d scaled(double s, const Eigen::Vector3d& v) { return s * v; }
inline Lanes3 scaled(const Eigen::Array2d& s, const Lanes3& v) { return v.colwise() * s; }
/// Component j: a double, or the lanes' j-th components.
inline double component(const Eigen::Vector3d& v, int j) { return v[j]; }
inline Eigen::Array2d component(const Lanes3& v, int j) { return v.col(j); }
/// x in every lane.
template <class T>
inline T filled(double x) {
    if constexpr (std::is_same_v<T, double>) return x;
    else return T::Constant(x);
}

/// q = (w, v) = (cos(|φ|/2), sin(|φ|/2) φ/|φ|) of rotation vector φ [rad]; R(q) = exp([φ]×).
template <class T>
struct UnitQuaternionOf {
    T w = filled<T>(1.0);
    Vec3Of<T> v = Vec3Of<T>::Zero();
};
using UnitQuaternion = UnitQuaternionOf<double>;
using UnitQuaternionLanes = UnitQuaternionOf<Eigen::Array2d>;

/// Lane j of two quaternions.
inline UnitQuaternion lane(const UnitQuaternionLanes& q, int j) { return {q.w[j], q.v.row(j).transpose()}; }

/// q of φ and the body angular velocity ω = J(φ)φ̇ [rad/s] (RotationVectorMaps' J φ̇, within rounding).
template <class T>
struct QuaternionAndRateOf {
    UnitQuaternionOf<T> q;
    Vec3Of<T> omega;
};
using QuaternionAndRate = QuaternionAndRateOf<double>;

/// R(l)ᵀ R(p) as a quaternion: conj(l) ⊗ p.
template <class T>
inline UnitQuaternionOf<T> relativeQuaternion(const UnitQuaternionOf<T>& l, const UnitQuaternionOf<T>& p) {
    return {l.w * p.w + dot(l.v, p.v), scaled(l.w, p.v) - scaled(p.w, l.v) - cross(l.v, p.v)};
}

/// (R − I) x of R = R(q), without the identity (small rotations keep their digits).
template <class T>
inline Vec3Of<T> turnTimes(const UnitQuaternionOf<T>& q, const Vec3Of<T>& x) {
    // R x = x + 2w (v × x) + 2 v × (v × x)
    const Vec3Of<T> c = cross(q.v, x);
    return 2.0 * (scaled(q.w, c) + cross(q.v, c));
}

/// (Rᵀ − I) x of R = R(q), without the identity.
template <class T>
inline Vec3Of<T> turnBackTimes(const UnitQuaternionOf<T>& q, const Vec3Of<T>& x) {
    // Rᵀ = R(conj q)
    const Vec3Of<T> c = cross(q.v, x);
    return 2.0 * (cross(q.v, c) - scaled(q.w, c));
}

/// Rᵀ x of R = R(q).
template <class T>
inline Vec3Of<T> rotateBack(const UnitQuaternionOf<T>& q, const Vec3Of<T>& x) {
    return x + turnBackTimes(q, x);
}

/// R(q) as a matrix, I + 2w[v]× + 2[v]×²: its small off-diagonal entries keep their digits.
inline Eigen::Matrix3d rotationOf(const UnitQuaternion& q) {
    const Eigen::Vector3d& v = q.v;
    const Eigen::Vector3d wv = q.w * v;
    Eigen::Matrix3d R;
    R << 1.0 - 2.0 * (v[1] * v[1] + v[2] * v[2]), 2.0 * (v[0] * v[1] - wv[2]), 2.0 * (v[0] * v[2] + wv[1]),
        2.0 * (v[0] * v[1] + wv[2]), 1.0 - 2.0 * (v[0] * v[0] + v[2] * v[2]), 2.0 * (v[1] * v[2] - wv[0]),
        2.0 * (v[0] * v[2] - wv[1]), 2.0 * (v[1] * v[2] + wv[0]), 1.0 - 2.0 * (v[0] * v[0] + v[1] * v[1]);
    return R;
}

namespace unit_quaternion_detail {
constexpr double kSeriesBelow = 0.05;  // as rotation_vector.cpp: |φ| for the maps, |v| for the log
constexpr double kSeriesBelow2 = kSeriesBelow * kSeriesBelow;  // compared with the squares: no square root

// sin(θ/2)/θ, cos(θ/2) and J's a = (1 − cos θ)/θ², b = (θ − sin θ)/θ³ of θ = |φ| from θ²; their
// series below 0.05 (truncation below 1e-16 there)
struct HalfAngle {
    double halfSinc, ch, a, b;
};
inline HalfAngle halfAngle(double t2) {
    if (t2 < kSeriesBelow2)  // by Horner's rule, the coefficients folded at compile time
        return {0.5 + t2 * (-1.0 / 48.0 + t2 * (1.0 / 3840.0 + t2 * (-1.0 / 645120.0))),
                1.0 + t2 * (-1.0 / 8.0 + t2 * (1.0 / 384.0 + t2 * (-1.0 / 46080.0))),
                0.5 + t2 * (-1.0 / 24.0 + t2 * (1.0 / 720.0 + t2 * (-1.0 / 40320.0))),
                1.0 / 6.0 + t2 * (-1.0 / 120.0 + t2 * (1.0 / 5040.0 + t2 * (-1.0 / 362880.0)))};
    // one division
    const double theta = std::sqrt(t2), sh = std::sin(0.5 * theta), ch = std::cos(0.5 * theta), inv = 1.0 / theta,
                 inv2 = inv * inv;
    return {sh * inv, ch, 2.0 * sh * sh * inv2, (theta - 2.0 * sh * ch) * inv2 * inv};
}

// q and ω = φ̇ − a φ × φ̇ + b φ × (φ × φ̇) from the half angle's terms
template <class T>
inline QuaternionAndRateOf<T> quaternionAndRate(const Vec3Of<T>& phi, const Vec3Of<T>& phidot, const T& halfSinc,
                                                const T& ch, const T& a, const T& b) {
    const Vec3Of<T> c = cross(phi, phidot);
    return {{ch, scaled(halfSinc, phi)}, phidot - scaled(a, c) + scaled(b, cross(phi, c))};
}

// the factor f of θ = f v (vectorOfQuaternion) from w and |v|²
inline double logFactor(double qw, double x2) {
    // |v| = sin(|θ|/2), w = cos(|θ|/2) for w ≥ 0; θ = 2 asin|v| v/|v|
    const double sign = qw < 0.0 ? -1.0 : 1.0, w = sign * qw;
    double factor;
    if (x2 < kSeriesBelow2 && w > 0.0)
        factor = 2.0 * (1.0 + x2 * (1.0 / 6.0 + x2 * (3.0 / 40.0 + x2 * (5.0 / 112.0 + x2 * (35.0 / 1152.0 + x2 * (63.0 / 2816.0))))));
    else {
        const double x = std::sqrt(x2);
        factor = 2.0 * std::atan2(x, w) / x;
    }
    return sign * factor;
}
}  // namespace unit_quaternion_detail

/// q of φ and its rate (inline: per RFE and output sample, a few products each), one rotation
/// or two.
inline QuaternionAndRate quaternionAndRate(const Eigen::Vector3d& phi, const Eigen::Vector3d& phidot) {
    const unit_quaternion_detail::HalfAngle h = unit_quaternion_detail::halfAngle(phi.squaredNorm());
    return unit_quaternion_detail::quaternionAndRate<double>(phi, phidot, h.halfSinc, h.ch, h.a, h.b);
}
inline QuaternionAndRateOf<Eigen::Array2d> quaternionAndRate(const Lanes3& phi, const Lanes3& phidot) {
    const Eigen::Array2d t2 = dot(phi, phi);
    const unit_quaternion_detail::HalfAngle h0 = unit_quaternion_detail::halfAngle(t2[0]),
                                            h1 = unit_quaternion_detail::halfAngle(t2[1]);
    return unit_quaternion_detail::quaternionAndRate<Eigen::Array2d>(
        phi, phidot, {h0.halfSinc, h1.halfSinc}, {h0.ch, h1.ch}, {h0.a, h1.a}, {h0.b, h1.b});
}

/// The rotation vector θ of q, |θ| ≤ π (q and −q are the same rotation); below |θ| ≈ 0.1 by the
/// series of asin(x)/x in x = |v| (no atan2), keeping a small relative rotation's digits.
inline Eigen::Vector3d vectorOfQuaternion(const UnitQuaternion& q) {
    return unit_quaternion_detail::logFactor(q.w, q.v.squaredNorm()) * q.v;
}
inline Lanes3 vectorOfQuaternion(const UnitQuaternionLanes& q) {
    const Eigen::Array2d x2 = dot(q.v, q.v);
    return scaled(Eigen::Array2d(unit_quaternion_detail::logFactor(q.w[0], x2[0]),
                                 unit_quaternion_detail::logFactor(q.w[1], x2[1])),
                  q.v);
}

}  // namespace rfem
