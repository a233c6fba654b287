// What the paper's Ω(q) does and does not do (docs/model.md, "The variants"): it couples an
// SDE's axial force with the rotations (tension stiffens, compression softens), and it does
// not foreshorten. A tip-loaded cantilever without axial force has Ω = 0 at the linear
// deflection, so static-linear and static-nonlinear give the same answer to rounding, even at a
// deflection of 15 % of L, with no shortening of the tip; with a tip tension the nonlinear
// deflection converges to beam-column theory, δ = P (kL − tanh kL) / (T k), k = √(T/EJ), at
// first order in 1/n (the deflection under a transverse load alone is second order).
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace rfem {
namespace {

constexpr double kColumnLength = 8.0;

Segment slenderSegment() { return test::uniformSegment(kColumnLength); }

Model cantilever(int n, Variant variant, const Eigen::Vector3d& tipForce) {
    ModelDefinition def;
    def.segments = {slenderSegment()};
    def.n = n;
    def.variant = variant;
    def.loads.push_back({kColumnLength, tipForce, Eigen::Vector3d::Zero()});
    return Model(def);
}

Eigen::VectorXd residual(const Model& model, const Eigen::VectorXd& q) {
    Eigen::VectorXd f(model.dofs()), Q(model.dofs());
    model.elasticForces(q.data(), f.data());
    model.externalLoads(0.0, Q.data());
    return f - Q;
}

// Newton on K q + Ω(q) = Q from the linear solution; the tangent by central differences, which
// are exact for the quadratic Ω (no truncation error).
Eigen::VectorXd nonlinearEquilibrium(const Model& model, int* iterations) {
    Eigen::VectorXd q = test::staticDeflection(model);
    const int nd = model.dofs();
    for (*iterations = 0; *iterations < 30; ++*iterations) {
        const Eigen::VectorXd r = residual(model, q);
        Eigen::VectorXd Q(nd);
        model.externalLoads(0.0, Q.data());
        if (r.norm() <= 1e-10 * Q.norm()) break;
        Eigen::MatrixXd J(nd, nd);
        for (int c = 0; c < nd; ++c) {
            const double h = 1e-6 * (1.0 + std::abs(q[c]));
            Eigen::VectorXd plus = q, minus = q;
            plus[c] += h, minus[c] -= h;
            J.col(c) = (residual(model, plus) - residual(model, minus)) / (2 * h);
        }
        q -= J.partialPivLu().solve(r);
    }
    return q;
}

// A tip force along axis 1 large enough to bend the tip by 15 % of L.
TEST(StaticVariants, TransverseTipLoadGivesIdenticalLinearAndNonlinearResults) {
    const Segment s = slenderSegment();
    const double P = 0.15 * kColumnLength / (std::pow(kColumnLength, 3) / (3.0 * s.E * s.J2) + s.a1 * kColumnLength / (s.G * s.F));
    for (int n : {4, 12, 40}) {
        SCOPED_TRACE(n);
        const Model linear = cantilever(n, Variant::StaticLinear, {P, 0, 0});
        const Model nonlinear = cantilever(n, Variant::StaticNonlinear, {P, 0, 0});
        const Eigen::VectorXd q = test::staticDeflection(linear);
        // Ω vanishes there: the linear deflection is the nonlinear equilibrium as it stands
        Eigen::VectorXd withOmega(q.size()), withoutOmega(q.size());
        nonlinear.elasticForces(q.data(), withOmega.data());
        linear.elasticForces(q.data(), withoutOmega.data());
        EXPECT_LE((withOmega - withoutOmega).norm(), 1e-15 * withoutOmega.norm());
        // Newton on the nonlinear equations lands there too (to the conditioning of K: axial
        // springs against bending of a thin section)
        int iterations = -1;
        const Eigen::VectorXd qn = nonlinearEquilibrium(nonlinear, &iterations);
        const TipDisplacement a = linear.tipDisplacement(q.data()), b = nonlinear.tipDisplacement(qn.data());
        EXPECT_NEAR(a.U2, b.U2, 1e-8 * std::abs(a.U2));
        const double expected = P * std::pow(kColumnLength, 3) / (3.0 * s.E * s.J2) * (1 - 1.0 / (4.0 * n * n)) +
                                s.a1 * P * kColumnLength / (s.G * s.F);
        EXPECT_NEAR(-a.U2, expected, 1e-9 * expected);  // ≈ 15 % of L
        // no foreshortening: beam theory shortens the tip by ∫ w'² / 2 ≈ 0.6 (0.15 L)² / L = 0.11 m
        EXPECT_LE(std::abs(b.U), 1e-9 * kColumnLength);
    }
}

// A tip tension T with the transverse force: Ω stiffens the link as beam-column theory does
// (first order in 1/n); a compression softens it. The linear variant sees neither.
TEST(StaticVariants, AxialForceStiffensAsBeamColumnTheory) {
    const Segment s = slenderSegment();
    const double EJ = s.E * s.J2, P = 0.01;
    const double T = 4.0 * EJ / (kColumnLength * kColumnLength), k = std::sqrt(T / EJ);  // kL = 2
    const double exact = P * (k * kColumnLength - std::tanh(k * kColumnLength)) / (T * k);
    const double bending = P * std::pow(kColumnLength, 3) / (3.0 * EJ);
    std::vector<double> errors;
    for (int n : {8, 16, 32, 64}) {
        int iterations = 0;
        const Model tension = cantilever(n, Variant::StaticNonlinear, {P, 0, T});
        const double u1 = -tension.tipDisplacement(nonlinearEquilibrium(tension, &iterations).data()).U2;
        EXPECT_LT(iterations, 30);
        errors.push_back(std::abs(u1 - exact) / exact);
        const Model linear = cantilever(n, Variant::StaticLinear, {P, 0, T});
        const double u1Linear = -linear.tipDisplacement(test::staticDeflection(linear).data()).U2;
        const double shear = s.a1 * P * kColumnLength / (s.G * s.F);
        EXPECT_NEAR(u1Linear, bending * (1 - 1.0 / (4.0 * n * n)) + shear, 1e-9 * bending);  // tension ignored
        EXPECT_LT(u1, 0.8 * u1Linear);  // kL = 2: the tension takes off more than 20 %
        const Model compression = cantilever(n, Variant::StaticNonlinear, {P, 0, -0.5 * T});
        EXPECT_GT(-compression.tipDisplacement(nonlinearEquilibrium(compression, &iterations).data()).U2, u1Linear);
    }
    // observed 2.8e-2, 1.5e-2, 7.9e-3, 4.1e-3: first order (the tension at the tip is a fixed
    // load, and the rigid elements see it at their centres: O(Δ) per end element)
    EXPECT_LT(errors.back(), 5e-3);
    for (size_t i = 1; i + 1 < errors.size(); ++i) EXPECT_NEAR(std::log2(errors[i] / errors[i + 1]), 1.0, 0.15) << i;
}

}  // namespace
}  // namespace rfem
