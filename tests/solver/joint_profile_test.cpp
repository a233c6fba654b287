// Joint profiles ψ(t) (docs/model.md §3, §6): derivatives against finite differences, smoothness at
// the ends of the maneuver and at knots, the paper's WI and WII formulas, and validation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "rfem/base_motion.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

using test::kPi;

JointProfile cycloidal(double a, double b, double start, double T) {
    JointProfile p;
    p.kind = JointProfile::Kind::Cycloidal;
    p.initial = a, p.final = b, p.start = start, p.duration = T;
    return p;
}

JointProfile spinUp(double initial, double rate, double start, double T) {
    JointProfile p;
    p.kind = JointProfile::Kind::SpinUp;
    p.initial = initial, p.rate = rate, p.start = start, p.duration = T;
    return p;
}

JointProfile keyframes(std::vector<double> times, std::vector<double> values, std::vector<double> velocities = {},
                       std::vector<double> accelerations = {}) {
    JointProfile p;
    p.kind = JointProfile::Kind::Keyframes;
    p.times = std::move(times), p.values = std::move(values);
    p.velocities = std::move(velocities), p.accelerations = std::move(accelerations);
    return p;
}

// A set of profiles of every kind, for the generic checks.
std::vector<JointProfile> allKinds() {
    JointProfile c;
    c.initial = 0.7;
    return {c,
            cycloidal(kPi, kPi / 4, 0.0, 15.0),
            cycloidal(-0.3, 1.2, 2.0, 0.8),
            spinUp(0.0, 6.0, 0.0, 15.0),
            spinUp(0.4, -2.5, 1.0, 3.0),
            keyframes({0.0, 1.0, 2.5, 4.0}, {0.0, 0.8, -0.4, 0.3}),
            keyframes({-1.0, 0.5, 2.0}, {1.0, 2.0, 1.5}, {0.3, -0.5, 0.2}, {0.0, 4.0, 0.0})};
}

// ψ̇ and ψ̈ equal central differences of ψ and ψ̇ at times spread over and beyond the maneuver.
TEST(JointProfile, DerivativesMatchFiniteDifferences) {
    const double h = 1e-5;
    int checked = 0;
    for (const JointProfile& p : allKinds()) {
        for (double t = -1.3; t < 20.0; t += 0.173) {
            const JointValue v = evaluateProfile(p, t);
            const JointValue vp = evaluateProfile(p, t + h), vm = evaluateProfile(p, t - h);
            const double fdVel = (vp.value - vm.value) / (2 * h);
            const double fdAcc = (vp.velocity - vm.velocity) / (2 * h);
            // h² ψ'''/6 truncation plus rounding of ψ/h: 1e-7 absolute is far below the scales
            EXPECT_NEAR(v.velocity, fdVel, 1e-7 * (1 + std::abs(v.velocity))) << "kind " << int(p.kind) << " t=" << t;
            EXPECT_NEAR(v.acceleration, fdAcc, 1e-6 * (1 + std::abs(v.acceleration)))
                << "kind " << int(p.kind) << " t=" << t;
            ++checked;
        }
    }
    EXPECT_GT(checked, 500);
}

// One-sided limit of ψ, ψ̇, ψ̈ at t0 from side ±1: linear extrapolation of the values at
// t0 ± ε and t0 ± 2ε, which removes the O(ε) term (the keyframes' jerk can be large).
JointValue oneSidedLimit(const JointProfile& p, double t0, double side) {
    const double e = 1e-6;
    const JointValue a = evaluateProfile(p, t0 + side * e), b = evaluateProfile(p, t0 + 2 * side * e);
    return {2 * a.value - b.value, 2 * a.velocity - b.velocity, 2 * a.acceleration - b.acceleration};
}

// Left and right limits of ψ, ψ̇ (and ψ̈ if `c2`) agree with each other and with the value at t0.
void expectContinuousAt(const JointProfile& p, double t0, bool c2, const std::string& what) {
    const JointValue l = oneSidedLimit(p, t0, -1.0), r = oneSidedLimit(p, t0, +1.0), m = evaluateProfile(p, t0);
    const double tol = 1e-6;  // O(ε²) remainder of the extrapolation and rounding; a jump is far larger
    EXPECT_NEAR(l.value, m.value, tol * (1 + std::abs(m.value))) << what << " value, left";
    EXPECT_NEAR(r.value, m.value, tol * (1 + std::abs(m.value))) << what << " value, right";
    EXPECT_NEAR(l.velocity, m.velocity, tol * (1 + std::abs(m.velocity))) << what << " velocity, left";
    EXPECT_NEAR(r.velocity, m.velocity, tol * (1 + std::abs(m.velocity))) << what << " velocity, right";
    if (c2) {
        EXPECT_NEAR(l.acceleration, m.acceleration, tol * (1 + std::abs(m.acceleration))) << what << " acc., left";
        EXPECT_NEAR(r.acceleration, m.acceleration, tol * (1 + std::abs(m.acceleration))) << what << " acc., right";
    }
}

// WI and WII are C² at the start and end of the maneuver: the base applies no sudden force.
TEST(JointProfile, CycloidalAndSpinUpAreC2AtStartAndEnd) {
    for (const JointProfile& p : {cycloidal(kPi, kPi / 2, 0.0, 15.0), cycloidal(-0.3, 1.2, 2.0, 0.8),
                                  spinUp(0.0, 6.0, 0.0, 15.0), spinUp(0.4, -2.5, 1.0, 3.0)}) {
        expectContinuousAt(p, p.start, true, "start, kind " + std::to_string(int(p.kind)));
        expectContinuousAt(p, p.start + p.duration, true, "end, kind " + std::to_string(int(p.kind)));
    }
}

// WI (docs/model.md §6): ψ = a at t ≤ 0, (a+b)/2 with peak rate 2(b−a)/T at T/2, b at T and after.
TEST(JointProfile, CycloidalDeploymentKeyValues) {
    const double a = kPi, b = kPi / 4, T = 15.0;
    const JointProfile p = cycloidal(a, b, 0.0, T);
    const JointValue v0 = evaluateProfile(p, 0.0), vh = evaluateProfile(p, T / 2), vT = evaluateProfile(p, T),
                     vA = evaluateProfile(p, T + 4.0), vB = evaluateProfile(p, -2.0);
    EXPECT_NEAR(v0.value, a, 1e-15);
    EXPECT_NEAR(v0.velocity, 0.0, 1e-15);
    EXPECT_NEAR(v0.acceleration, 0.0, 1e-15);
    EXPECT_NEAR(vB.value, a, 1e-15);
    EXPECT_NEAR(vh.value, (a + b) / 2, 1e-14);
    EXPECT_NEAR(vh.velocity, 2 * (b - a) / T, 1e-14);
    EXPECT_NEAR(vh.acceleration, 0.0, 1e-14);
    EXPECT_NEAR(vT.value, b, 1e-14);
    EXPECT_NEAR(vT.velocity, 0.0, 1e-14);
    EXPECT_NEAR(vT.acceleration, 0.0, 1e-14);
    EXPECT_EQ(vA.value, b);
    EXPECT_EQ(vA.velocity, 0.0);
    EXPECT_EQ(vA.acceleration, 0.0);
}

// WI against ψ(t) = a + (b − a)(t − (T/2π) sin(2πt/T))/T written out, also with a start offset.
TEST(JointProfile, CycloidalMatchesPaperFormula) {
    const double a = kPi, b = kPi / 2, T = 15.0;
    for (double start : {0.0, 1.5}) {
        const JointProfile p = cycloidal(a, b, start, T);
        for (double t = start; t <= start + T; t += 0.37) {
            const double s = t - start;
            const double psi = a + (b - a) * (s - T / (2 * kPi) * std::sin(2 * kPi * s / T)) / T;
            EXPECT_NEAR(evaluateProfile(p, t).value, psi, 1e-14) << "t=" << t;
        }
    }
}

// WII (docs/model.md §6): ψ = (Ω/T)[t²/2 + (T/2π)²(cos(2πt/T) − 1)] on [0, T], Ωt − ΩT/2 after;
// so ψ(T) = ΩT/2 and the rate reaches Ω at T and stays there.
TEST(JointProfile, SpinUpMatchesPaperFormula) {
    const double W = 6.0, T = 15.0;
    const JointProfile p = spinUp(0.0, W, 0.0, T);
    for (double t = 0.0; t <= T; t += 0.41) {
        const double psi = W / T * (t * t / 2 + std::pow(T / (2 * kPi), 2) * (std::cos(2 * kPi * t / T) - 1));
        EXPECT_NEAR(evaluateProfile(p, t).value, psi, 1e-12) << "t=" << t;
    }
    const JointValue vT = evaluateProfile(p, T);
    EXPECT_NEAR(vT.value, W * T / 2, 1e-12);
    EXPECT_NEAR(vT.velocity, W, 1e-13);
    EXPECT_NEAR(vT.acceleration, 0.0, 1e-13);
    EXPECT_NEAR(evaluateProfile(p, T / 2).acceleration, 2 * W / T, 1e-13);  // peak (Ω/T)(1 − cos π)
    for (double t : {T + 0.5, 20.0, 100.0}) {
        const JointValue v = evaluateProfile(p, t);
        EXPECT_NEAR(v.value, W * t - W * T / 2, 1e-12) << "t=" << t;
        EXPECT_EQ(v.velocity, W) << "t=" << t;
        EXPECT_EQ(v.acceleration, 0.0) << "t=" << t;
    }
    const JointValue before = evaluateProfile(p, -1.0);
    EXPECT_EQ(before.value, 0.0);
    EXPECT_EQ(before.velocity, 0.0);
}

// WII with an initial angle and a start time shifts the formula: ψ = ψ0 + f(t − start).
TEST(JointProfile, SpinUpWithOffsetAndStart) {
    const double W = -2.5, T = 3.0, psi0 = 0.4, start = 1.0;
    const JointProfile p = spinUp(psi0, W, start, T);
    for (double t : {0.0, 1.0, 1.7, 2.5, 4.0, 9.0}) {
        const double s = std::max(0.0, t - start);
        const double f = s <= T ? W / T * (s * s / 2 + std::pow(T / (2 * kPi), 2) * (std::cos(2 * kPi * s / T) - 1))
                                : W * s - W * T / 2;
        EXPECT_NEAR(evaluateProfile(p, t).value, psi0 + f, 1e-13) << "t=" << t;
    }
}

// Keyframes pass through every knot, with given velocities and accelerations honoured (at the
// end knots the acceleration as the limit from inside the knot range).
TEST(JointProfile, KeyframesHonourKnotData) {
    const std::vector<double> ts = {-1.0, 0.5, 2.0, 2.2, 5.0}, ys = {1.0, 2.0, 1.5, 1.6, -0.5},
                              vs = {0.3, -0.5, 0.2, 1.0, 0.0}, as = {1.5, 4.0, -1.0, 2.0, -3.0};
    const JointProfile full = keyframes(ts, ys, vs, as);
    const JointProfile valuesOnly = keyframes(ts, ys);
    for (size_t k = 0; k < ts.size(); ++k) {
        const JointValue v = evaluateProfile(full, ts[k]);
        EXPECT_NEAR(v.value, ys[k], 1e-13) << "knot " << k;
        EXPECT_NEAR(v.velocity, vs[k], 1e-12) << "knot " << k;
        EXPECT_NEAR(evaluateProfile(valuesOnly, ts[k]).value, ys[k], 1e-13) << "knot " << k;
        if (k > 0 && k + 1 < ts.size()) {
            EXPECT_NEAR(v.acceleration, as[k], 1e-11) << "knot " << k;
            // default accelerations are zero (base_motion.hpp)
            EXPECT_NEAR(evaluateProfile(valuesOnly, ts[k]).acceleration, 0.0, 1e-11) << "knot " << k;
        }
    }
    EXPECT_NEAR(oneSidedLimit(full, ts.front(), +1.0).acceleration, as.front(), 1e-6);
    EXPECT_NEAR(oneSidedLimit(full, ts.back(), -1.0).acceleration, as.back(), 1e-6);
}

// Keyframes are C² at interior knots (left and right limits of ψ, ψ̇, ψ̈ agree), and C¹ at the
// end knots where they continue with the end velocity.
TEST(JointProfile, KeyframesAreC2AtInteriorKnots) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-2.0, 2.0), dt(0.2, 1.5);
    for (int trial = 0; trial < 5; ++trial) {
        std::vector<double> ts{u(rng)}, ys{u(rng)}, vs{u(rng)}, as{u(rng)};
        for (int k = 1; k < 6; ++k) ts.push_back(ts.back() + dt(rng)), ys.push_back(u(rng)), vs.push_back(u(rng)),
                                    as.push_back(u(rng));
        for (const JointProfile& p : {keyframes(ts, ys), keyframes(ts, ys, vs), keyframes(ts, ys, vs, as)}) {
            for (size_t k = 1; k + 1 < ts.size(); ++k)
                expectContinuousAt(p, ts[k], true, "trial " + std::to_string(trial) + " knot " + std::to_string(k));
            expectContinuousAt(p, ts.front(), p.accelerations.empty(), "first knot");
            expectContinuousAt(p, ts.back(), p.accelerations.empty(), "last knot");
        }
    }
}

// A constant profile is constant with zero rates.
TEST(JointProfile, ConstantIsConstant) {
    JointProfile p;
    p.initial = -1.25;
    for (double t : {-5.0, 0.0, 3.0, 1e3}) {
        const JointValue v = evaluateProfile(p, t);
        EXPECT_EQ(v.value, -1.25);
        EXPECT_EQ(v.velocity, 0.0);
        EXPECT_EQ(v.acceleration, 0.0);
    }
}

// validateProfile accepts good profiles and names what is wrong with bad ones.
TEST(JointProfile, ValidateRejectsBadInput) {
    for (const JointProfile& p : allKinds()) EXPECT_EQ(validateProfile(p), "") << "kind " << int(p.kind);
    EXPECT_NE(validateProfile(cycloidal(0, 1, 0, 0.0)), "");
    EXPECT_NE(validateProfile(cycloidal(0, 1, 0, -2.0)), "");
    EXPECT_NE(validateProfile(cycloidal(0, 1, 0, std::nan(""))), "");
    EXPECT_NE(validateProfile(spinUp(0, 6, 0, 0.0)), "");
    EXPECT_NE(validateProfile(spinUp(0, 6, 0, -15.0)), "");
    EXPECT_NE(validateProfile(keyframes({0, 1, 1}, {0, 1, 2})), "") << "repeated time";
    EXPECT_NE(validateProfile(keyframes({0, 2, 1}, {0, 1, 2})), "") << "decreasing time";
    EXPECT_NE(validateProfile(keyframes({0, 1, 2}, {0, 1})), "") << "values size";
    EXPECT_NE(validateProfile(keyframes({0, 1, 2}, {0, 1, 2}, {0, 1})), "") << "velocities size";
    EXPECT_NE(validateProfile(keyframes({0, 1, 2}, {0, 1, 2}, {}, {0, 1, 2, 3})), "") << "accelerations size";
    EXPECT_NE(validateProfile(keyframes({0, 1, 2}, {0, 1, 2}, {}, {1, 0, 0})), "") << "nonzero end acceleration breaks C²";
    EXPECT_EQ(validateProfile(keyframes({0, 1, 2}, {0, 1, 2}, {}, {0, 5, 0})), "") << "interior accelerations are free";
    EXPECT_NE(validateProfile(keyframes({0}, {0})), "") << "a single knot";
    EXPECT_NE(validateProfile(keyframes({}, {})), "") << "no knots";
}

}  // namespace
}  // namespace rfem
