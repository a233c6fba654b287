// Kinetic terms of one RFE (docs/model.md §4): the closed forms (20)–(22) of kineticBlock against the
// trace definitions M_pq = tr(S_pq U), B_pq = 2 tr(S_pq V), C_pq = tr(S_pq W), F_p = tr(S_p0 W),
// and, independently, against Lagrange's equations of the kinetic energy ½ tr(Ḃ H Ḃᵀ) by
// finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_support.hpp"

namespace rfem {
namespace {

using Mat4 = Eigen::Matrix4d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// The linearised transform (5) of RFE i for q_i = [x1 x2 x3 φ1 φ2 φ3].
Mat4 linearisedTransform(const Vec6& q) {
    Mat4 A;
    A << 1, -q[5], q[4], q[0],  //
        q[5], 1, -q[3], q[1],   //
        -q[4], q[3], 1, q[2],   //
        0, 0, 0, 1;
    return A;
}

// D_j = ∂A_i/∂q_j; A_i is affine in q, so A_i(e_j) − A_i(0) is exact.
std::array<Mat4, 6> transformDerivatives() {
    std::array<Mat4, 6> D;
    for (int j = 0; j < 6; ++j) D[j] = linearisedTransform(Vec6::Unit(j)) - Mat4::Identity();
    return D;
}

Mat4 pseudoInertia(const RigidElement& el) { return Eigen::Vector4d(el.h1, el.h2, el.h3, el.m).asDiagonal(); }

Mat4 translationAlong3(double x3) {
    Mat4 T = Mat4::Identity();
    T(2, 3) = x3;
    return T;
}

// The kinetic terms by their trace definitions, for an RFE whose frame {i'} moves as A, Ȧ, Ä.
struct TraceTerms {
    Mat6 M, B, C;
    Vec6 F;
};
TraceTerms traceTerms(const RigidElement& el, const Mat4& A, const Mat4& Ad, const Mat4& Add) {
    const std::array<Mat4, 6> D = transformDerivatives();
    const Mat4 H = pseudoInertia(el);
    const Mat4 U = A.transpose() * A, V = Ad.transpose() * A, W = Add.transpose() * A;
    TraceTerms r;
    for (int p = 0; p < 6; ++p) {
        for (int q = 0; q < 6; ++q) {
            const Mat4 S = D[p] * H * D[q].transpose();
            r.M(p, q) = (S * U).trace();
            r.B(p, q) = 2.0 * (S * V).trace();
            r.C(p, q) = (S * W).trace();
        }
        r.F[p] = (D[p] * H * W).trace();
    }
    return r;
}

// |a − b| ≤ tol · scale within each 3×3 block of a 6×6 matrix, scale = the block's max|b|
// (translations and rotations have very different scales), but at least floor · max|b| over the
// whole matrix (blocks that vanish: exactly in the traces, to rounding in finite differences).
void expectBlocksNear(const Mat6& a, const Mat6& b, double tol, const std::string& what, double floor = 1e-6) {
    const double whole = b.cwiseAbs().maxCoeff();
    for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) {
            const Eigen::Matrix3d ab = a.block<3, 3>(3 * r, 3 * c), bb = b.block<3, 3>(3 * r, 3 * c);
            const double scale = std::max(bb.cwiseAbs().maxCoeff(), floor * whole);
            EXPECT_LE((ab - bb).cwiseAbs().maxCoeff(), tol * scale)
                << what << " block (" << r << "," << c << ")\n got\n" << ab << "\n expected\n" << bb;
        }
}
// The same for the translation and rotation halves of a 6-vector.
void expectHalvesNear(const Vec6& a, const Vec6& b, double tol, const std::string& what, double floor = 1e-6) {
    const double whole = b.cwiseAbs().maxCoeff();
    for (int h = 0; h < 2; ++h) {
        const double scale = std::max(b.segment<3>(3 * h).cwiseAbs().maxCoeff(), floor * whole);
        EXPECT_LE((a - b).segment<3>(3 * h).cwiseAbs().maxCoeff(), tol * scale)
            << what << (h ? " rotations" : " translations") << "\n got " << a.transpose() << "\n expected "
            << b.transpose();
    }
}

// RFEs to test: the paper's n = 6 division and elements with random, comparable h values
// (so that no term hides behind a larger one).
std::vector<RigidElement> testElements(std::mt19937& rng) {
    std::vector<RigidElement> els;
    const LinkDivision div = divideLink(test::paperSegments(), 6);
    for (int i = 1; i <= div.n; ++i) els.push_back(div.elements[i]);
    std::uniform_real_distribution<double> u(0.1, 2.0), x(-3.0, 3.0);
    for (int k = 0; k < 6; ++k) {
        RigidElement el;
        el.h1 = u(rng), el.h2 = u(rng), el.h3 = u(rng), el.m = u(rng), el.x3c = x(rng);
        els.push_back(el);
    }
    return els;
}

// Closed forms (20)–(22) equal the trace definitions for random rigid motions and many RFEs.
TEST(KineticTerms, ClosedFormsMatchTraceDefinitions) {
    std::mt19937 rng(41);
    const std::vector<RigidElement> els = testElements(rng);
    for (int trial = 0; trial < 10; ++trial) {
        const BasePose base = test::randomRigidMotion(rng);
        for (size_t e = 0; e < els.size(); ++e) {
            const RigidElement& el = els[e];
            const Mat4 T = translationAlong3(el.x3c);
            const Mat4 A = base.A0 * T, Ad = base.A0dot * T, Add = base.A0ddot * T;
            const TraceTerms ref = traceTerms(el, A, Ad, Add);
            const KineticBlock kb = kineticBlock(el, Ad.transpose() * A, Add.transpose() * A);
            const std::string at = "trial " + std::to_string(trial) + " element " + std::to_string(e);
            expectBlocksNear(Mat6(kb.M.asDiagonal()), ref.M, 1e-12, at + " M");
            expectBlocksNear(kb.B, ref.B, 1e-12, at + " B");
            expectBlocksNear(kb.C, ref.C, 1e-12, at + " C");
            expectHalvesNear(kb.F, ref.F, 1e-12, at + " F");
        }
    }
}

// tr(S_pq U) is the constant diagonal (m, m, m, h2+h3, h1+h3, h1+h2) for any rigid pose
// (U = AᵀA with a rotation block), and kineticBlock's M is that diagonal.
TEST(KineticTerms, MassMatrixIsConstantDiagonal) {
    std::mt19937 rng(43);
    const std::vector<RigidElement> els = testElements(rng);
    for (int trial = 0; trial < 5; ++trial) {
        const BasePose base = test::randomRigidMotion(rng);
        for (const RigidElement& el : els) {
            const Mat4 A = base.A0 * translationAlong3(el.x3c);
            const TraceTerms ref = traceTerms(el, A, Mat4::Zero(), Mat4::Zero());
            Vec6 diag;
            diag << el.m, el.m, el.m, el.h2 + el.h3, el.h1 + el.h3, el.h1 + el.h2;
            const Mat6 expected = diag.asDiagonal();
            EXPECT_LE((ref.M - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());
            // the smallest entries matter too: compare the diagonal entry by entry
            for (int j = 0; j < 6; ++j) EXPECT_NEAR(ref.M(j, j), diag[j], 1e-12 * diag[j]) << "entry " << j;
            const KineticBlock kb = kineticBlock(el, Mat4::Zero(), Mat4::Zero());
            for (int j = 0; j < 6; ++j) EXPECT_NEAR(kb.M[j], diag[j], 1e-14 * diag[j]) << "entry " << j;
            // a base at rest has no B, C, F
            EXPECT_EQ(kb.B.norm(), 0.0);
            EXPECT_EQ(kb.C.norm(), 0.0);
            EXPECT_EQ(kb.F.norm(), 0.0);
        }
    }
}

// Model::kineticBlocks for the paper's scene (WI) equals the traces with A_i0 = A0 · translation
// (0, 0, x3c_i), at times during the deployment.
TEST(KineticTerms, ModelBlocksOfPaperSceneMatchTraces) {
    const Scene scene = loadScene(test::scenePath("deployment.toml"));
    const Model model(scene.model);
    ASSERT_EQ(model.rfeCount(), 6);
    for (double t : {1.0, 4.2, 7.5, 11.3, 14.0}) {
        const BasePose base = model.basePose(t);
        const std::vector<KineticBlock> blocks = model.kineticBlocks(base);
        ASSERT_EQ(static_cast<int>(blocks.size()), model.rfeCount());
        for (int i = 1; i <= model.rfeCount(); ++i) {
            const RigidElement& el = model.division().elements[i];
            const Mat4 T = translationAlong3(el.x3c);
            const TraceTerms ref = traceTerms(el, base.A0 * T, base.A0dot * T, base.A0ddot * T);
            const KineticBlock& kb = blocks[i - 1];
            const std::string at = "t=" + std::to_string(t) + " RFE " + std::to_string(i);
            expectBlocksNear(Mat6(kb.M.asDiagonal()), ref.M, 1e-12, at + " M");
            expectBlocksNear(kb.B, ref.B, 1e-12, at + " B");
            expectBlocksNear(kb.C, ref.C, 1e-12, at + " C");
            expectHalvesNear(kb.F, ref.F, 1e-12, at + " F");
        }
    }
}

// Kinetic energy of one RFE, ½ tr(Ḃ H Ḃᵀ) with B = A_i0 · A_i(q), its frame moving with the base.
class KineticEnergy {
public:
    KineticEnergy(const BaseChain& chain, const RigidElement& el) : chain_(chain), el_(el) {}
    double operator()(const Vec6& q, const Vec6& qd, double t) const {
        const BasePose base = evaluateBase(chain_, t);
        const Mat4 T = translationAlong3(el_.x3c);
        const Mat4 A = base.A0 * T, Ad = base.A0dot * T;
        const Mat4 Ai = linearisedTransform(q), Aid = linearisedTransform(qd) - Mat4::Identity();
        const Mat4 Bd = Ad * Ai + A * Aid;
        return 0.5 * (Bd * pseudoInertia(el_) * Bd.transpose()).trace();
    }

private:
    const BaseChain& chain_;
    RigidElement el_;
};

// d/dt ∂T/∂q̇ − ∂T/∂q at t0 along q(t) = q0 + q̇0 s + ½ q̈0 s², by finite differences: the partial
// derivatives by central differences (exact for T quadratic in q and q̇), the time derivative by
// Richardson-extrapolated central differences.
Vec6 lagrangeOperator(const KineticEnergy& T, const Vec6& q0, const Vec6& qd0, const Vec6& qdd0, double t0) {
    auto dTdqd = [&](double s) {
        const Vec6 q = q0 + qd0 * s + 0.5 * qdd0 * s * s, qd = qd0 + qdd0 * s;
        Vec6 g;
        for (int p = 0; p < 6; ++p) {
            const Vec6 e = Vec6::Unit(p);
            g[p] = (T(q, qd + e, t0 + s) - T(q, qd - e, t0 + s)) / 2.0;
        }
        return g;
    };
    auto central = [&](double h) -> Vec6 { return (dTdqd(h) - dTdqd(-h)) / (2 * h); };
    const double h = 2e-3;
    const Vec6 ddt = (4.0 * central(h / 2) - central(h)) / 3.0;
    Vec6 dTdq;
    for (int p = 0; p < 6; ++p) {
        const Vec6 e = Vec6::Unit(p) * 0.5;
        dTdq[p] = (T(q0 + e, qd0, t0) - T(q0 - e, qd0, t0)) / 1.0;
    }
    return ddt - dTdq;
}

// Base chains for the Lagrange check: the paper's WI and WII manipulators and a chain with a
// sliding joint and a random last transform.
std::vector<std::pair<BaseChain, double>> lagrangeBases() {
    std::vector<std::pair<BaseChain, double>> out;
    out.push_back({loadScene(test::scenePath("deployment.toml")).model.base, 5.3});
    out.push_back({loadScene(test::scenePath("spinup.toml")).model.base, 9.1});
    BaseChain c;
    DhJoint j1, j2, j3;
    j1.profile.kind = JointProfile::Kind::SpinUp, j1.profile.rate = 2.0, j1.profile.duration = 3.0;
    j2.type = DhJoint::Type::Sliding, j2.alpha = 0.7, j2.a = 0.4, j2.d = 1.0;
    j2.profile.kind = JointProfile::Kind::Cycloidal, j2.profile.initial = 0.0, j2.profile.final = 1.5;
    j2.profile.duration = 4.0;
    j3.alpha = -1.1, j3.a = 1.2, j3.theta = 0.3;
    j3.profile.kind = JointProfile::Kind::Cycloidal, j3.profile.initial = -1.0, j3.profile.final = 2.0;
    j3.profile.duration = 5.0;
    c.joints = {j1, j2, j3};
    std::mt19937 rng(47);
    c.lastToBase.block<3, 3>(0, 0) = test::randomRotation(rng);
    c.lastToBase.block<3, 1>(0, 3) = Eigen::Vector3d(0.3, -0.2, 0.5);
    out.push_back({c, 2.2});
    return out;
}

// Lagrange's equations of the kinetic energy give M q̈ + B q̇ + C q + F of kineticBlock, for random
// q, q̇, q̈ (a check of the whole derivation (15)–(22), not only of the closed forms).
TEST(KineticTerms, LagrangeEquationsOfKineticEnergyByFiniteDifferences) {
    std::mt19937 rng(53);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const std::vector<RigidElement> els = testElements(rng);
    for (const auto& [chain, t0] : lagrangeBases()) {
        const BasePose base = evaluateBase(chain, t0);
        for (size_t e : {size_t(1), size_t(5), size_t(7), size_t(10)}) {
            const RigidElement& el = els[e];
            const KineticEnergy T(chain, el);
            const Mat4 Tc = translationAlong3(el.x3c);
            const Mat4 A = base.A0 * Tc, Ad = base.A0dot * Tc, Add = base.A0ddot * Tc;
            const KineticBlock kb = kineticBlock(el, Ad.transpose() * A, Add.transpose() * A);
            for (int trial = 0; trial < 3; ++trial) {
                Vec6 q, qd, qdd;
                for (int j = 0; j < 6; ++j) q[j] = 0.1 * u(rng), qd[j] = u(rng), qdd[j] = u(rng);
                const Vec6 lhs = lagrangeOperator(T, q, qd, qdd, t0);
                const Vec6 rhs = kb.M.asDiagonal() * qdd + kb.B * qd + kb.C * q + kb.F;
                expectHalvesNear(rhs, lhs, 1e-6, "t0=" + std::to_string(t0) + " element " + std::to_string(e));
            }
        }
    }
}

// The same, term by term: with q, q̇, q̈ = 0 or a unit vector the Lagrange operator gives F and
// the columns of M, B, C separately, so no error can cancel between terms.
TEST(KineticTerms, LagrangeEquationsTermByTerm) {
    std::mt19937 rng(59);
    const std::vector<RigidElement> els = testElements(rng);
    for (const auto& [chain, t0] : lagrangeBases()) {
        const BasePose base = evaluateBase(chain, t0);
        for (size_t e : {size_t(2), size_t(8)}) {
            const RigidElement& el = els[e];
            const KineticEnergy T(chain, el);
            const Mat4 Tc = translationAlong3(el.x3c);
            const Mat4 A = base.A0 * Tc, Ad = base.A0dot * Tc, Add = base.A0ddot * Tc;
            const KineticBlock kb = kineticBlock(el, Ad.transpose() * A, Add.transpose() * A);
            const Vec6 z = Vec6::Zero();
            const Vec6 F = lagrangeOperator(T, z, z, z, t0);
            Mat6 M, B, C;
            for (int j = 0; j < 6; ++j) {
                const Vec6 ej = Vec6::Unit(j);
                M.col(j) = lagrangeOperator(T, z, z, ej, t0) - F;
                B.col(j) = lagrangeOperator(T, z, ej, z, t0) - F;
                C.col(j) = lagrangeOperator(T, ej, z, z, t0) - F;
            }
            const std::string at = "t0=" + std::to_string(t0) + " element " + std::to_string(e);
            // vanishing blocks come out of the differences as rounding noise (~1e-11 absolute)
            const double floor = 1e-4;
            expectHalvesNear(kb.F, F, 1e-6, at + " F", floor);
            expectBlocksNear(Mat6(kb.M.asDiagonal()), M, 1e-6, at + " M", floor);
            expectBlocksNear(kb.B, B, 1e-6, at + " B", floor);
            expectBlocksNear(kb.C, C, 1e-6, at + " C", floor);
        }
    }
}

}  // namespace
}  // namespace rfem
