// The SDE of the exact variant: its forces against finite differences of its energy, its
// dampers against the rates of its deformation, objectivity, and the closed circle of a
// cantilever under the tip moment 2πEJ1/L.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "exact_sde.hpp"
#include "rotation_vector.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

using Vec3 = Eigen::Vector3d;

// SDE 5 of the paper's link at n = 6: in segment 2, so its point is offset by e from the centres
SpringDampingElement paperSde() {
    SpringDampingElement s = divideLink(test::paperSegments(), 6).springs[4];
    s.dc = {0.3 * s.c[0], 0.2 * s.c[1], 0.1 * s.c[2]};
    s.dk = {0.5 * s.k[0], 0.4 * s.k[1], 0.6 * s.k[2]};
    return s;
}

Vec3 randomVector(std::mt19937& rng, double size) {
    std::uniform_real_distribution<double> u(-size, size);
    return {u(rng), u(rng), u(rng)};
}

// Poses of l and p deformed far from the small-angle range
void randomDeformedPair(std::mt19937& rng, const SpringDampingElement& s, ElementPose& l, ElementPose& p) {
    l = elementPose(rotationOfVector(randomVector(rng, 1.0)), randomVector(rng, 0.5));
    const Eigen::Matrix3d Rp = l.R * rotationOfVector(randomVector(rng, 0.6));
    const Vec3 etaL(s.etaL[0], s.etaL[1], s.etaL[2]), etaP(s.etaP[0], s.etaP[1], s.etaP[2]);
    // the SDE points nearly together: o_M − o_F = u_p − u_l + (R_p − I)η_p − (R_l − I)η_l small
    const Vec3 up = l.u + l.turn * etaL - (Rp - Eigen::Matrix3d::Identity()) * etaP + randomVector(rng, 0.01);
    p = elementPose(Rp, up);
}

ElementPose moved(const ElementPose& pose, int coordinate, double h) {
    if (coordinate < 3) return elementPose(pose.R, pose.u + h * Vec3::Unit(coordinate));
    return elementPose(pose.R * rotationOfVector(h * Vec3::Unit(coordinate - 3)), pose.u);
}

// every property of the SDE holds for both measures of its rotation
class ExactSdeMeasure : public ::testing::TestWithParam<SdeRotation> {};

TEST_P(ExactSdeMeasure, SpringForcesAreMinusTheGradientOfTheEnergy) {
    const SpringDampingElement s = paperSde();
    std::mt19937 rng(11);
    for (int trial = 0; trial < 10; ++trial) {
        ElementPose l, p;
        randomDeformedPair(rng, s, l, p);
        const ExactSdeWrenches w = exactSdeWrenches(s, l, p, {}, {}, false, GetParam());
        Eigen::Matrix<double, 12, 1> analytic, numeric;
        analytic << w.onL.force, w.onL.torque, w.onP.force, w.onP.torque;
        const double h = 1e-7;
        for (int c = 0; c < 6; ++c) {
            numeric[c] = -(exactSdeEnergy(s, moved(l, c, h), p, GetParam()) - exactSdeEnergy(s, moved(l, c, -h), p, GetParam())) / (2 * h);
            numeric[6 + c] = -(exactSdeEnergy(s, l, moved(p, c, h), GetParam()) - exactSdeEnergy(s, l, moved(p, c, -h), GetParam())) / (2 * h);
        }
        EXPECT_LT(test::relativeError(analytic, numeric), 1e-6) << "trial " << trial;
    }
}

// θ̇, ḋ by central differences of the deformation along the motion of both RFEs
Eigen::Matrix<double, 6, 1> deformationRates(const SpringDampingElement& s, const ElementPose& l, const ElementPose& p,
                                             const ElementVelocity& vl, const ElementVelocity& vp, SdeRotation measure) {
    const double h = 1e-6;
    const auto advance = [](const ElementPose& pose, const ElementVelocity& v, double dt) {
        return elementPose(pose.R * rotationOfVector(dt * v.w), pose.u + dt * v.v);
    };
    const ExactSdeDeformation plus = exactSdeDeformation(s, advance(l, vl, h), advance(p, vp, h), measure);
    const ExactSdeDeformation minus = exactSdeDeformation(s, advance(l, vl, -h), advance(p, vp, -h), measure);
    Eigen::Matrix<double, 6, 1> rates;
    rates << (plus.theta - minus.theta) / (2 * h), (plus.d - minus.d) / (2 * h);
    return rates;
}

TEST_P(ExactSdeMeasure, DamperForcesAreTheGradientOfTheDissipationInTheRates) {
    // D = ½ Σ dk θ̇² + ½ Σ dc ḋ² is quadratic in the velocities: its gradient in them, by
    // central differences, is minus the damper wrench
    SpringDampingElement s = paperSde();
    SpringDampingElement dampersOnly = s;
    dampersOnly.c = {0.0, 0.0, 0.0};
    dampersOnly.k = {0.0, 0.0, 0.0};
    std::mt19937 rng(12);
    for (int trial = 0; trial < 5; ++trial) {
        ElementPose l, p;
        randomDeformedPair(rng, s, l, p);
        const ElementVelocity vl{randomVector(rng, 1.0), randomVector(rng, 1.0)};
        const ElementVelocity vp{randomVector(rng, 1.0), randomVector(rng, 1.0)};
        const auto dissipation = [&](const ElementVelocity& a, const ElementVelocity& b) {
            const Eigen::Matrix<double, 6, 1> r = deformationRates(s, l, p, a, b, GetParam());
            double D = 0.0;
            for (int j = 0; j < 3; ++j) D += 0.5 * (s.dk[j] * r[j] * r[j] + s.dc[j] * r[3 + j] * r[3 + j]);
            return D;
        };
        const ExactSdeWrenches w = exactSdeWrenches(dampersOnly, l, p, vl, vp, true, GetParam());
        Eigen::Matrix<double, 12, 1> analytic, numeric;
        analytic << w.onL.force, w.onL.torque, w.onP.force, w.onP.torque;
        const double h = 1e-3;
        for (int c = 0; c < 12; ++c) {
            ElementVelocity al = vl, bl = vl, ap = vp, bp = vp;
            ElementVelocity& a = c < 6 ? al : ap;
            ElementVelocity& b = c < 6 ? bl : bp;
            Vec3& ua = (c % 6) < 3 ? a.v : a.w;
            Vec3& ub = (c % 6) < 3 ? b.v : b.w;
            ua[c % 3] += h;
            ub[c % 3] -= h;
            numeric[c] = -(dissipation(al, ap) - dissipation(bl, bp)) / (2 * h);
        }
        EXPECT_LT(test::relativeError(analytic, numeric), 1e-5) << "trial " << trial;
    }
}

TEST_P(ExactSdeMeasure, RigidMotionOfBothElementsChangesNoForce) {
    const SpringDampingElement s = paperSde();
    std::mt19937 rng(13);
    for (int trial = 0; trial < 10; ++trial) {
        ElementPose l, p;
        randomDeformedPair(rng, s, l, p);
        const ElementVelocity vl{randomVector(rng, 1.0), randomVector(rng, 1.0)};
        const ElementVelocity vp{randomVector(rng, 1.0), randomVector(rng, 1.0)};
        const Eigen::Matrix3d Q = test::randomRotation(rng);
        const Vec3 shift = randomVector(rng, 3.0);
        // absolute centres x = (0, 0, x3c) + u move to Q x + shift
        const Vec3 cl(0.0, 0.0, s.x3e - s.etaL[2]), cp(0.0, 0.0, s.x3e - s.etaP[2]);
        const ElementPose l2 = elementPose(Q * l.R, Q * (cl + l.u) + shift - cl);
        const ElementPose p2 = elementPose(Q * p.R, Q * (cp + p.u) + shift - cp);
        // velocities rotated with the frame; body angular velocities are unchanged
        const ElementVelocity vl2{Q * vl.v, vl.w}, vp2{Q * vp.v, vp.w};
        const ExactSdeWrenches a = exactSdeWrenches(s, l, p, vl, vp, true, GetParam());
        const ExactSdeWrenches b = exactSdeWrenches(s, l2, p2, vl2, vp2, true, GetParam());
        const double scale = a.onP.force.norm() + a.onP.torque.norm();
        EXPECT_LT((b.onL.force - Q * a.onL.force).norm(), 1e-12 * scale);
        EXPECT_LT((b.onP.force - Q * a.onP.force).norm(), 1e-12 * scale);
        EXPECT_LT((b.onL.torque - a.onL.torque).norm(), 1e-12 * scale);
        EXPECT_LT((b.onP.torque - a.onP.torque).norm(), 1e-12 * scale);
        const ExactSdeDeformation da = exactSdeDeformation(s, l, p, GetParam()),
                                  db = exactSdeDeformation(s, l2, p2, GetParam());
        EXPECT_LT((da.theta - db.theta).norm() + (da.d - db.d).norm(), 1e-13);
    }
}

// The cause of the first order of the euler-xyz measure: a helix (constant bending κ1, κ2 and
// twist κ3 along a uniform piece of length L) has the strain energy ½L Σ EJ_j κ_j² of its rod.
// Split into n SDEs each relative rotation is exp(Δ[κ]×), Δ = L/n: its rotation vector is Δκ
// exactly, so the chain's energy is the rod's at every n; its Euler angles carry quadratic
// terms (θ3 = Δκ3 + ½Δ²κ1κ2 …), an O(Δ) relative error in the energy.
double helixEnergyError(const Segment& seg, int n, const Vec3& kappa, SdeRotation measure) {
    const LinkDivision div = divideLink({seg}, n);
    const double delta = seg.length / n;
    double energy = 0.0;
    for (int i = 1; i <= n; ++i) {
        SpringDampingElement sde = div.springs[i - 1];
        sde.c = {0.0, 0.0, 0.0};  // the rotational part alone: no centre line to fit
        const ElementPose l = elementPose(rotationOfVector((i - 1) * delta * kappa), Vec3::Zero());
        const ElementPose p = elementPose(rotationOfVector(i * delta * kappa), Vec3::Zero());
        energy += exactSdeEnergy(sde, l, p, measure);
    }
    const double rod = 0.5 * seg.length *
                       (seg.E * seg.J1 * kappa[0] * kappa[0] + seg.E * seg.J2 * kappa[1] * kappa[1] +
                        seg.G * seg.kappa * kappa[2] * kappa[2]);
    return (energy - rod) / rod;
}

TEST(ExactSde, HelixEnergyIsTheRodsAtEveryNWithTheRotationVectorAndFirstOrderWithEulerAngles) {
    Segment seg = test::uniformSegment(2.0);
    seg.J2 = 0.5 * seg.J1;  // unequal bending stiffnesses: the quadratic terms do not cancel
    const Vec3 kappa(0.6, -0.4, 0.5);  // 1/m: about 1 rad of bending and twist over the piece
    for (int n : {4, 8, 16, 32})
        EXPECT_LT(std::abs(helixEnergyError(seg, n, kappa, SdeRotation::RotationVector)), 1e-13) << "n = " << n;
    for (int n : {8, 16, 32}) {
        const double coarse = helixEnergyError(seg, n, kappa, SdeRotation::EulerXyz);
        const double fine = helixEnergyError(seg, 2 * n, kappa, SdeRotation::EulerXyz);
        EXPECT_GT(std::abs(coarse), 1e-3) << "n = " << n;
        EXPECT_NEAR(coarse / fine, 2.0, 0.15) << "n = " << n;  // halves with Δ: first order
    }
}

// The rotation vector has no preferred end: p seen from l is l seen from p, reversed
TEST(ExactSde, RotationVectorMeasureIsAntisymmetricInItsTwoElementsEulerAnglesAreNot) {
    const SpringDampingElement s = paperSde();
    std::mt19937 rng(14);
    for (int trial = 0; trial < 10; ++trial) {
        const ElementPose l = elementPose(rotationOfVector(randomVector(rng, 1.0)), Vec3::Zero());
        const Vec3 psi = randomVector(rng, 0.2);
        const ElementPose p = elementPose(l.R * rotationOfVector(psi), Vec3::Zero());
        const Vec3 lp = exactSdeDeformation(s, l, p, SdeRotation::RotationVector).theta;
        const Vec3 pl = exactSdeDeformation(s, p, l, SdeRotation::RotationVector).theta;
        EXPECT_LT((lp - psi).norm(), 1e-14);
        EXPECT_LT((lp + pl).norm(), 1e-14);
        const Vec3 lpEuler = exactSdeDeformation(s, l, p, SdeRotation::EulerXyz).theta;
        const Vec3 plEuler = exactSdeDeformation(s, p, l, SdeRotation::EulerXyz).theta;
        // the asymmetry is second order in ψ: products ψ_iψ_j
        const double quadratic = std::abs(psi[0] * psi[1]) + std::abs(psi[1] * psi[2]) + std::abs(psi[0] * psi[2]);
        EXPECT_GT((lpEuler + plEuler).norm(), 0.2 * quadratic);
        EXPECT_LT((lpEuler + plEuler).norm(), 3.0 * quadratic);
    }
}

// Static equilibrium of a cantilever of n RFEs under a tip moment (fixed in {r}), by Newton's
// method on the wrench balance with body-fixed rotation increments (no parametrisation, so
// rotations of any size), in load steps. Returns the final poses of RFEs 0..n.
std::vector<ElementPose> bendByTipMoment(const LinkDivision& div, const Vec3& moment, SdeRotation measure) {
    const int n = div.n;
    std::vector<ElementPose> pose(n + 1);  // undeformed
    const auto residual = [&](const std::vector<ElementPose>& at, const Vec3& m) {
        Eigen::VectorXd r = Eigen::VectorXd::Zero(6 * n);
        for (int i = 1; i <= n; ++i) {
            const ExactSdeWrenches w = exactSdeWrenches(div.springs[i - 1], at[i - 1], at[i], {}, {}, false, measure);
            r.segment<3>(6 * (i - 1)) += w.onP.force;
            r.segment<3>(6 * (i - 1) + 3) += w.onP.torque;
            if (i > 1) {
                r.segment<3>(6 * (i - 2)) += w.onL.force;
                r.segment<3>(6 * (i - 2) + 3) += w.onL.torque;
            }
        }
        r.segment<3>(6 * (n - 1) + 3) += at[n].R.transpose() * m;
        return r;
    };
    const auto perturbed = [&](const std::vector<ElementPose>& at, const Eigen::VectorXd& delta) {
        std::vector<ElementPose> out = at;
        for (int i = 1; i <= n; ++i)
            out[i] = elementPose(at[i].R * rotationOfVector(delta.segment<3>(6 * (i - 1) + 3)),
                                 at[i].u + delta.segment<3>(6 * (i - 1)));
        return out;
    };
    const int loadSteps = 20;
    for (int step = 1; step <= loadSteps; ++step) {
        const Vec3 m = moment * static_cast<double>(step) / loadSteps;
        for (int it = 0; it < 30; ++it) {
            const Eigen::VectorXd r = residual(pose, m);
            Eigen::MatrixXd J(6 * n, 6 * n);
            for (int c = 0; c < 6 * n; ++c) {
                Eigen::VectorXd e = Eigen::VectorXd::Zero(6 * n);
                const double h = c % 6 < 3 ? 1e-8 : 1e-6;
                e[c] = h;
                J.col(c) = (residual(perturbed(pose, e), m) - residual(perturbed(pose, -e), m)) / (2 * h);
            }
            const Eigen::VectorXd delta = J.partialPivLu().solve(-r);
            pose = perturbed(pose, delta);
            if (delta.cwiseAbs().maxCoeff() < 1e-14) break;
        }
    }
    return pose;
}

class CircleClosure : public ::testing::TestWithParam<std::tuple<int, SdeRotation>> {};

TEST_P(CircleClosure, TipMomentTwoPiEJOverLClosesTheCantileverIntoACircle) {
    const double L = 2.0;
    const Segment seg = test::uniformSegment(L);
    const LinkDivision div = divideLink({seg}, std::get<0>(GetParam()));
    const double M = 2.0 * M_PI * seg.E * seg.J1 / L;
    const std::vector<ElementPose> pose = bendByTipMoment(div, Vec3(M, 0.0, 0.0), std::get<1>(GetParam()));
    const int n = div.n;
    const Vec3 eta(0.0, 0.0, L - div.elements[n].x3c);
    const Vec3 tip = Vec3(0.0, 0.0, div.elements[n].x3c) + pose[n].u + pose[n].R * eta;
    EXPECT_LT(tip.norm(), 1e-9 * L) << "tip at " << tip.transpose();
    // the tip element has turned a full revolution: back to its undeformed orientation
    EXPECT_LT((pose[n].R - Eigen::Matrix3d::Identity()).norm(), 1e-9);
    // and half way it stood on the far side of the circle, L/π away
    const Vec3 half = Vec3(0.0, 0.0, div.elements[n / 2].x3c) + pose[n / 2].u;
    if (n % 2 == 0) {
        EXPECT_NEAR(half.norm(), L / M_PI, 0.02 * L) << half.transpose();
    }
}

// named n<RFEs>_<measure>, so that the long 40-RFE ones can be labelled by name (tests/solver/CMakeLists.txt)
INSTANTIATE_TEST_SUITE_P(Rfes, CircleClosure,
                         ::testing::Combine(::testing::Values(3, 10, 40),
                                            ::testing::Values(SdeRotation::RotationVector, SdeRotation::EulerXyz)),
                         [](const ::testing::TestParamInfo<std::tuple<int, SdeRotation>>& p) {
                             return "n" + std::to_string(std::get<0>(p.param)) +
                                    (std::get<1>(p.param) == SdeRotation::RotationVector ? "_RotationVector" : "_EulerXyz");
                         });

using test::measureName;

INSTANTIATE_TEST_SUITE_P(Measures, ExactSdeMeasure, ::testing::Values(SdeRotation::RotationVector, SdeRotation::EulerXyz),
                         measureName);

}  // namespace
}  // namespace rfem
